find_package(mujoco REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
poise_module(sim
  SOURCES mjcf.cpp mujoco_reference.cpp collision_box.cpp plant.cpp statics_link.cpp push_scenario.cpp push_capacity.cpp
          push_spec.cpp
  DEPS poise_dyn poise_ctrl poise_stability PRIVATE mujoco::mujoco nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(poise_sim PUBLIC Threads::Threads)
