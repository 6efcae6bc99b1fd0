# gait: underactuated kneed biped (thesis ch. 4), compass gait and Garcia's simplest walker; Boost.Odeint
# (headers) for the ODEs, nlohmann_json for the walker spec, Cairo (SVG surface) for the gait figures
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
poise_module(gait
  SOURCES chain.cpp ground.cpp integrate.cpp kneed_walker.cpp compass_gait.cpp simplest_walker.cpp
          walker.cpp limit_cycle.cpp gains_search.cpp walker_spec.cpp plot.cpp
  DEPS poise_core Eigen3::Eigen Boost::headers)
target_link_libraries(poise_gait PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
find_package(Threads REQUIRED)
target_link_libraries(poise_gait PUBLIC Threads::Threads)
