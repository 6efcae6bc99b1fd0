find_package(CGAL REQUIRED)
poise_module(geom SOURCES kernel.cpp exact_input.cpp curves/jet.cpp curves/polynomial.cpp
  curves/ellipse.cpp curves/conic_bezier.cpp curves/cubic_spline.cpp DEPS poise_core CGAL::CGAL)
