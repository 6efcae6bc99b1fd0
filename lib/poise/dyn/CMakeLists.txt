find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
poise_module(dyn
  SOURCES model.cpp denoc.cpp inverse_dynamics.cpp inertia_matrix.cpp forward_dynamics.cpp model_json.cpp
          model_urdf.cpp
  DEPS poise_core Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json PkgConfig::URDFDOM)
