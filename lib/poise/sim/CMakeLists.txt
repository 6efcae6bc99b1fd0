find_package(mujoco REQUIRED)
poise_module(sim SOURCES mjcf.cpp mujoco_reference.cpp DEPS poise_dyn PRIVATE mujoco::mujoco)
