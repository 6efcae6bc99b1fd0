# gait: underactuated kneed biped (thesis ch. 4), compass gait and Garcia's simplest walker; Boost.Odeint
# (headers) for the ODEs and nlohmann_json for the walker spec, both private (no public header includes them)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
poise_module(gait
  SOURCES chain.cpp ground.cpp integrate.cpp kneed_walker.cpp compass_gait.cpp simplest_walker.cpp
          walker.cpp limit_cycle.cpp gains_search.cpp walker_spec.cpp stick.cpp
  DEPS poise_core Eigen3::Eigen PRIVATE Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
