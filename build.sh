#!/usr/bin/env bash
# poise build driver: installs what is missing (Debian 12, as root), configures and builds Release into
# build/, then runs the requested job.
#   ./build.sh demo      region plotter on the bundled stairs scene (figure in build/demo/)
#   ./build.sh test      the whole test suite (ctest)
#   ./build.sh figures   regenerate every figure in figures/
#   ./build.sh bench     run the benchmarks (Google Benchmark), results on stdout
#   ./build.sh build     only set up and build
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
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)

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
  -h|--help|help)
    sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' ;;
  *)
    echo "build.sh: unknown job '$job' (demo, test, figures, bench, build)" >&2; exit 2 ;;
esac
