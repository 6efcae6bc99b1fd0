# test_gait: every .cpp here (chain_vs_dyn.cpp also links poise_dyn, the independent route); the CLI
# cases (cmd_walk.cpp) parse the JSON of `poise walk` / `poise gains`
find_package(nlohmann_json 3 REQUIRED)
file(GLOB _gait_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
poise_test(gait SOURCES ${_gait_tests} DEPS nlohmann_json::nlohmann_json poise_dyn)
