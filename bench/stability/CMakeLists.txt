# bench_stability: exact equilibrium region and per-CG verdicts against the per-CG LP baseline (GLPK, what peer
# tools do), stability verdicts against a precomputed region, and a full `check` from a parsed scene.
# GLPK is linked by this benchmark only, never by lib/.
find_library(POISE_BENCH_GLPK_LIBRARY glpk REQUIRED)
find_path(POISE_BENCH_GLPK_INCLUDE_DIR glpk.h REQUIRED)
add_executable(bench_stability bench_stability.cpp)
target_link_libraries(bench_stability PRIVATE poise::stability poise::io poise::viz benchmark::benchmark poise_warnings
  ${POISE_BENCH_GLPK_LIBRARY})
target_include_directories(bench_stability PRIVATE ${POISE_BENCH_GLPK_INCLUDE_DIR})
target_compile_definitions(bench_stability PRIVATE POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # example scenes
# bench_dynamic: the dynamic criterion's verdict against the kinematic one on the same scenes
add_executable(bench_dynamic bench_dynamic.cpp)
target_link_libraries(bench_dynamic PRIVATE poise::stability benchmark::benchmark poise_warnings)
