add_executable(bench_gait bench_gait.cpp)
target_link_libraries(bench_gait PRIVATE poise::gait benchmark::benchmark poise_warnings)
