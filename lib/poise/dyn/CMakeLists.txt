find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
poise_module(dyn
  SOURCES model.cpp denoc.cpp inverse_dynamics.cpp inertia_matrix.cpp forward_dynamics.cpp model_json.cpp
          model_urdf.cpp
  DEPS poise_core Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json PkgConfig::URDFDOM)

# Cairo line plots for the dynamics figures (kept out of poise_dyn, which is Eigen-only)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(poise_dyn_plot STATIC plot/line_plot.cpp)
add_library(poise::dyn_plot ALIAS poise_dyn_plot)
target_include_directories(poise_dyn_plot PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>)
target_link_libraries(poise_dyn_plot PUBLIC poise_core PRIVATE PkgConfig::CAIRO poise_warnings)

# the nine-link biped gait figures (figures/gen/dyn.sh runs it)
add_executable(poise_dyn_gait_figures ${PROJECT_SOURCE_DIR}/examples/dyn_biped9_gait.cpp)
target_link_libraries(poise_dyn_gait_figures PRIVATE poise_dyn poise_dyn_plot poise_warnings)
