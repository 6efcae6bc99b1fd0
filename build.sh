#!/usr/bin/env bash
# poise build driver: installs what is missing (Debian 12, as root), configures and builds Release into
# build/, then runs the requested job.
#   ./build.sh demo      region plotter on the bundled stairs scene (figure in build/demo/)
#   ./build.sh test      the whole test suite (ctest)
#   ./build.sh figures   regenerate every figure in figures/
#   ./build.sh bench     run the benchmarks (Google Benchmark), results on stdout
#   ./build.sh build     only set up and build
#   ./build.sh fuzz [S]  libFuzzer harnesses (clang, ASan+UBSan) in build-fuzz/, each run S seconds (default 60)
#   ./build.sh test-asan the test suite built with ASan+UBSan in build-asan/
#   ./build.sh test-tsan the threaded tests (POISE_TSAN_TESTS, a ctest regex) with ThreadSanitizer in build-tsan/
set -euo pipefail
cd "$(dirname "$0")"
job=${1:-build}
BUILD_DIR=${POISE_BUILD_DIR:-build}
JOBS=${POISE_JOBS:-$(nproc)}

# Debian packages poise builds against (never vendored); libqhull-dev because Debian's mujoco CMake config
# names /usr/include/libqhull_r as an include directory without depending on it
PACKAGES=(cmake g++ make pkg-config ccache
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev catch2 nlohmann-json3-dev libcli11-dev
  libbenchmark-dev libcairo2-dev libmujoco-dev libqhull-dev liburdfdom-dev libglpk-dev librsvg2-bin
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  clang-14 libclang-rt-14-dev)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "build.sh: installing ${missing[*]}" >&2
    if [[ $(id -u) -ne 0 ]]; then
      echo "build.sh: missing packages and not root; install them: apt-get install -y ${missing[*]}" >&2
      exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y --no-install-recommends "${missing[@]}"
  fi
}

configure_and_build() {
  local werror=OFF
  [[ "${CI:-}" == "true" ]] && werror=ON
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DPOISE_WERROR=$werror >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# a sanitizer tree: configure_sanitized DIR "FLAGS" [cmake args...]; built with -g at POISE_SAN_OPT (default
# -O1; the CI's readers stage uses -O0, which compiles the CGAL-heavy units in about half the time),
# separate from build/
configure_sanitized() {
  local dir=$1 flags=$2
  shift 2
  local werror=OFF cxxflags="$flags -fno-omit-frame-pointer"
  [[ "${CI:-}" == "true" ]] && werror=ON
  # GCC 12 at -O1 with sanitizers reports maybe-uninitialized inside CGAL's filtered predicates (a false
  # positive: Epic_converter's pair); clang has no such warning and would reject the option under -Werror
  [[ "${CXX:-c++}" == *clang* ]] || cxxflags+=" -Wno-maybe-uninitialized"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOISE_WERROR=$werror \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${POISE_SAN_OPT:--O1} -g -DNDEBUG" -DCMAKE_CXX_FLAGS="$cxxflags" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" "$@" >/dev/null
}

# ASan+UBSan: every UB report is fatal; leaks are reported (LeakSanitizer is part of ASan)
ASAN_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
FUZZERS=(scene walker_spec dh_json urdf push_spec)

case "$job" in
  build)
    install_missing; configure_and_build ;;
  demo)
    install_missing; configure_and_build
    # the region plotter on the bundled stairs scene (prints where the figures are)
    "$BUILD_DIR/tools/poise/poise" demo --out-dir "$BUILD_DIR/demo" ;;
  test)
    install_missing; configure_and_build
    (cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS") ;;
  figures)
    install_missing; configure_and_build
    export POISE="$PWD/$BUILD_DIR/tools/poise/poise" POISE_BUILD_DIR="$PWD/$BUILD_DIR"
    for s in figures/gen/*.sh; do
      echo "build.sh: $s" >&2
      bash "$s"
    done ;;
  bench)
    install_missing; configure_and_build
    for b in "$BUILD_DIR"/bench/*/bench_*; do
      [[ -x "$b" ]] && "$b" --benchmark_min_time=0.2
    done ;;
  fuzz)
    # ./build.sh fuzz [SECONDS]: one harness at a time (the machine's cores are shared); findings (crash-*,
    # leak-*, timeout-*, oom-*) land in build-fuzz/findings/ and make the job fail
    install_missing
    seconds=${2:-60}
    CC=clang-14 CXX=clang++-14 configure_sanitized build-fuzz "$ASAN_FLAGS -fsanitize=fuzzer-no-link" \
      -DPOISE_FUZZ=ON -DPOISE_BUILD_TESTS=OFF -DPOISE_BUILD_BENCH=OFF -DPOISE_SKIP_MODULES=viz
    cmake --build build-fuzz -j "$JOBS" --target "${FUZZERS[@]/#/fuzz_}"
    mkdir -p build-fuzz/findings
    status=0
    for h in "${FUZZERS[@]}"; do
      corpus=build-fuzz/corpus/$h
      mkdir -p "$corpus"
      case "$h" in
        scene) cp examples/*.json examples/theory/*.json examples/consumer/stance.json "$corpus"/ ;;
        walker_spec) cp examples/walkers/*.json "$corpus"/ ;;
        dh_json) cp examples/models/*.json "$corpus"/ ;;
        urdf) cp tests/fuzz/seeds/urdf/*.urdf tests/sim/data/*.urdf "$corpus"/ ;;
        push_spec) cp tests/fuzz/seeds/push_spec/*.json "$corpus"/ ;;  # the tiny model in seeds/push_model (biped12: 7 MB of meshes per input)
      esac
      cp tests/fuzz/regressions/"$h"-* "$corpus"/ 2>/dev/null || true  # former findings
      echo "build.sh: fuzz_$h for ${seconds}s" >&2
      LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp ASAN_OPTIONS=detect_leaks=1 build-fuzz/tests/fuzz/fuzz_$h "$corpus" -max_total_time="$seconds" \
        -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        -artifact_prefix=build-fuzz/findings/$h- 2>&1 | tee build-fuzz/fuzz_$h.log | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
      [[ ${PIPESTATUS[0]} -eq 0 ]] || { echo "build.sh: fuzz_$h found a problem (build-fuzz/findings/)" >&2; status=1; }
    done
    exit $status ;;
  test-asan)
    install_missing
    # POISE_ASAN_TARGETS (build targets), POISE_ASAN_TESTS and POISE_ASAN_EXCLUDE (ctest regexes) pick a subset;
    # POISE_ASAN_DIR: the tree (default build-asan; e.g. a clang tree beside the GCC one)
    asan_dir=${POISE_ASAN_DIR:-build-asan}
    # the Python module is not built: a sanitized extension needs the sanitizer runtime preloaded into python
    configure_sanitized "$asan_dir" "$ASAN_FLAGS" -DPOISE_BUILD_BENCH=OFF -DPOISE_BUILD_PYTHON=OFF
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp}
    # shellcheck disable=SC2086
    cmake --build "$asan_dir" -j "$JOBS" ${POISE_ASAN_TARGETS:+--target $POISE_ASAN_TARGETS}
    (cd "$asan_dir" && ctest --output-on-failure -j "$JOBS" ${POISE_ASAN_TESTS:+-R "$POISE_ASAN_TESTS"} \
      -E "^install:${POISE_ASAN_EXCLUDE:+|$POISE_ASAN_EXCLUDE}") ;;  # (the install test builds an unsanitized consumer)
  test-tsan)
    # the paths that run threads: core/parallel, sweep workers, gains workers, push --capacity workers
    # (test_core, test_viz, test_gait, test_sim, the CLI)
    install_missing
    configure_sanitized build-tsan "-fsanitize=thread" -DPOISE_BUILD_BENCH=OFF -DPOISE_BUILD_PYTHON=OFF
    # shellcheck disable=SC2086
    cmake --build build-tsan -j "$JOBS" --target ${POISE_TSAN_TARGETS:-test_core test_viz test_gait test_sim poise_cli}
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
    # (never the install test: "gains" would match its "against")
    (cd build-tsan && ctest --output-on-failure -j "$JOBS" -E "^install:" \
      -R "${POISE_TSAN_TESTS:-parallel_for|interrupt|sweep|gains_search|poise gains|capacity|thread}") ;;
  -h|--help|help)
    sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' ;;
  *)
    echo "build.sh: unknown job '$job' (demo, test, figures, bench, build, fuzz, test-asan, test-tsan)" >&2; exit 2 ;;
esac
