find_package(CGAL REQUIRED)
poise_module(geom SOURCES kernel.cpp exact_input.cpp DEPS poise_core CGAL::CGAL)
