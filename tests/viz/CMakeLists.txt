# viz tests: the plotting layer, the stance plotter, the sweep and the gait figures;
# the determinism and CLI checks run the `poise` executable in separate processes
poise_test(viz SOURCES page.cpp axes.cpp chart.cpp plot.cpp sweep.cpp walk_figures.cpp)
if(TARGET poise_cli)
  add_dependencies(test_viz poise_cli)
  target_compile_definitions(test_viz PRIVATE POISE_CLI="$<TARGET_FILE:poise_cli>")
endif()
