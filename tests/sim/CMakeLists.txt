find_package(mujoco REQUIRED)
poise_test(sim DEPS mujoco::mujoco)
