find_package(mujoco REQUIRED)
add_executable(bench_dyn bench_dyn.cpp)
target_link_libraries(bench_dyn PRIVATE poise_dyn poise_sim mujoco::mujoco benchmark::benchmark poise_warnings)
target_compile_definitions(bench_dyn PRIVATE POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
