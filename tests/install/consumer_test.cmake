# Installs the current poise build into a temporary prefix, then configures, builds and runs (ctest) the
# separate project examples/consumer against it with find_package(poise). Run with cmake -P:
#   -DPOISE_BUILD_DIR=<main build dir> -DPOISE_SOURCE_DIR=<source> -DWORK_DIR=<scratch dir>
#   [-DPOISE_TARGETS="poise_core;...;poise_cli"] [-DCMAKE_GENERATOR=...] [-DCXX_COMPILER=...]
foreach(v POISE_BUILD_DIR POISE_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: ${step} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "consumer test: ${step}: ok")
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(cbuild ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# cmake --install needs every installed target built; building them is a no-op after a full build
if(DEFINED POISE_TARGETS AND NOT POISE_TARGETS STREQUAL "")
  set(_targets "")
  foreach(t IN LISTS POISE_TARGETS)
    list(APPEND _targets --target ${t})
  endforeach()
  run("build the installed targets" ${CMAKE_COMMAND} --build ${POISE_BUILD_DIR} ${_targets})
endif()
run("install into ${prefix}" ${CMAKE_COMMAND} --install ${POISE_BUILD_DIR} --prefix ${prefix})

foreach(f lib/cmake/poise/poiseConfig.cmake include/poise/testing.hpp include/poise/stability/certify.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "consumer test: ${prefix}/${f} was not installed")
  endif()
endforeach()

set(gen_args "")
if(DEFINED CMAKE_GENERATOR AND NOT CMAKE_GENERATOR STREQUAL "")
  list(APPEND gen_args -G ${CMAKE_GENERATOR})
endif()
if(DEFINED CXX_COMPILER AND NOT CXX_COMPILER STREQUAL "")
  list(APPEND gen_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
# only the installed prefix (plus the system) may satisfy find_package(poise): the build tree is not on the
# path and the user package registry is off
run("configure the consumer" ${CMAKE_COMMAND} -S ${POISE_SOURCE_DIR}/examples/consumer -B ${cbuild} ${gen_args}
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DEXPECTED_POISE_DIR=${prefix}/lib/cmake/poise)
run("build the consumer" ${CMAKE_COMMAND} --build ${cbuild})
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${cbuild} --output-on-failure
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "consumer ctest output:\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer test: the consumer's ctest failed (exit ${rc})")
endif()
# the consumer must have run at least its two tests (the positive and the negative certificate)
if(NOT out MATCHES "100% tests passed, 0 tests failed out of [2-9]")
  message(FATAL_ERROR "consumer test: unexpected ctest summary")
endif()
message(STATUS "consumer test: passed")
