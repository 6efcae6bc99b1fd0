find_package(Eigen3 3.4 REQUIRED NO_MODULE)
poise_module(ctrl
  SOURCES centroidal_momentum.cpp momentum_null_space.cpp support_polygon.cpp computed_torque.cpp
          push_controller.cpp
  DEPS poise_dyn Eigen3::Eigen)
