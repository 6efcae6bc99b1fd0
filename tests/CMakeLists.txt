find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2 main, compiled once
add_library(poise_test_main OBJECT main.cpp)
target_link_libraries(poise_test_main PUBLIC Catch2::Catch2)

# poise_test(<module> [SOURCES ...] [DEPS ...]): one executable test_<module> per module; tests are at the
# mirrored path tests/<module>/<file>.cpp; every TEST_CASE becomes a ctest test
function(poise_test module)
  cmake_parse_arguments(PT "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT PT_SOURCES)
    file(GLOB PT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  endif()
  add_executable(test_${module} ${PT_SOURCES} $<TARGET_OBJECTS:poise_test_main>)
  target_link_libraries(test_${module} PRIVATE poise::${module} Catch2::Catch2 poise_warnings ${PT_DEPS})
  target_include_directories(test_${module} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_${module} PRIVATE
    POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" POISE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(test_${module} TEST_PREFIX "${module}: " DISCOVERY_TIMEOUT 60)
endfunction()

# a module's tests: tests/<module>/CMakeLists.txt if present (extra deps), else every .cpp there
foreach(m IN LISTS POISE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m})
    file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.cpp)
    if(_srcs)
      poise_test(${m} SOURCES ${_srcs})
    endif()
  endif()
endforeach()

# suites that are not one module's: CLI end-to-end tests, installed-package consumer
foreach(d IN ITEMS tools cli install python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
