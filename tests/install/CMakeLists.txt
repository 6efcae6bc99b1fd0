# Installed-package test: cmake --install of this build into a temporary prefix, then the separate project
# examples/consumer (find_package(poise), Catch2 matchers of poise/testing.hpp) is configured, built and run
# with ctest. Defined once, here or (until `install` is among the test directories) in tests/tools/.
get_property(_done GLOBAL PROPERTY POISE_CONSUMER_TEST_DEFINED)
if(NOT _done)
  set_property(GLOBAL PROPERTY POISE_CONSUMER_TEST_DEFINED TRUE)
  set(_targets "")
  foreach(m IN LISTS POISE_MODULES)
    list(APPEND _targets poise_${m})
  endforeach()
  if(TARGET poise_cli)
    list(APPEND _targets poise_cli)
  endif()
  string(REPLACE ";" "\\;" _targets_arg "${_targets}")
  add_test(NAME "install: consumer project against the installed package"
    COMMAND ${CMAKE_COMMAND} -DPOISE_BUILD_DIR=${PROJECT_BINARY_DIR} -DPOISE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_test "-DPOISE_TARGETS=${_targets_arg}"
      -DCMAKE_GENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
  set_tests_properties("install: consumer project against the installed package" PROPERTIES
    TIMEOUT 900 RUN_SERIAL TRUE)
endif()
