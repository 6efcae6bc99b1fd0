# bench_curves: the verdict on rational-only scenes given with plain radius sides (the form the analysis had
# before generic curves) against the same scenes through the curve path (centre-form sides σ = ρ/|n|, as the
# curve builders produce them), in one process.
add_executable(bench_curves bench_curves.cpp)
target_link_libraries(bench_curves PRIVATE poise::stability poise::io benchmark::benchmark poise_warnings)
