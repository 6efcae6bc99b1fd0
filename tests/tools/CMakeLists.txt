# Tests that need more than one module or extra test-only dependencies (GLPK, GMP), plus the CLI and
# installed-package tests (plain add_test scripts). GLPK is linked here only, never by lib/; the oracle's own
# numerics are long double.
find_library(POISE_GLPK_LIBRARY glpk REQUIRED)
find_path(POISE_GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(POISE_GMPXX_LIBRARY gmpxx REQUIRED)
find_library(POISE_GMP_LIBRARY gmp REQUIRED)

if(NOT "stability" IN_LIST POISE_MODULES OR NOT "io" IN_LIST POISE_MODULES)
  return()  # development builds that skip the statics modules
endif()
set(_tools_sources ${CMAKE_CURRENT_SOURCE_DIR}/equilibrium_random.cpp ${CMAKE_CURRENT_SOURCE_DIR}/oracle_curves.cpp)
list(APPEND _tools_sources ${CMAKE_CURRENT_SOURCE_DIR}/oracle_random.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dynamic_oracle.cpp)
list(APPEND _tools_sources ${CMAKE_CURRENT_SOURCE_DIR}/oracle_root_points.cpp ${CMAKE_CURRENT_SOURCE_DIR}/oracle_lines.cpp)
add_executable(test_tools ${_tools_sources} $<TARGET_OBJECTS:poise_test_main>)
target_link_libraries(test_tools PRIVATE poise::poise Catch2::Catch2 poise_warnings ${POISE_GLPK_LIBRARY} ${POISE_GMPXX_LIBRARY}
  ${POISE_GMP_LIBRARY})
target_include_directories(test_tools PRIVATE ${PROJECT_SOURCE_DIR}/tests ${POISE_GLPK_INCLUDE_DIR})
target_compile_definitions(test_tools PRIVATE
  POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" POISE_BINARY_DIR="${PROJECT_BINARY_DIR}")
catch_discover_tests(test_tools TEST_PREFIX "tools: " DISCOVERY_TIMEOUT 60)

# `poise certify|check|region` exit codes 0/1/2 on good and bad scene files
if(TARGET poise_cli AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh)
  add_test(NAME "tools: cli exit codes"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:poise_cli>
      ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/cli_tmp)
endif()
