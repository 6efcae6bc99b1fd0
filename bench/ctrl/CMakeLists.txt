find_package(mujoco REQUIRED)
add_executable(bench_push bench_push.cpp)
target_link_libraries(bench_push PRIVATE poise_ctrl poise_sim mujoco::mujoco benchmark::benchmark poise_warnings)
target_compile_definitions(bench_push PRIVATE POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
