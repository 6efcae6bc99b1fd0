# viz: every figure of poise (Cairo is linked here only, privately: no public header includes it). The
# plotting layer (page, axes, chart, stick_figure), the stance plotter and its sweep map, the gait figures.
# Doubles only here; geom::to_double is the door from exact values.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
poise_module(viz
  SOURCES page.cpp axes.cpp chart.cpp stick_figure.cpp plot.cpp sweep.cpp walk_figures.cpp push_figures.cpp
  DEPS poise_io poise_stability poise_geom poise_gait poise_sim PRIVATE PkgConfig::CAIRO Threads::Threads)
