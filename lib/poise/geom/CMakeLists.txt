find_package(CGAL REQUIRED)
poise_module(geom SOURCES kernel.cpp algebraic.cpp algebraic_parse.cpp exact_input.cpp curves/jet.cpp curves/polynomial.cpp
  curves/ellipse.cpp curves/conic_bezier.cpp curves/cubic_spline.cpp curves/fillet_polyline.cpp DEPS poise_core CGAL::CGAL)
