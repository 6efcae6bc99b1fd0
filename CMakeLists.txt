cmake_minimum_required(VERSION 3.25)
project(poise VERSION 0.1.0 LANGUAGES CXX C)

# build policy: C++17, no extensions, warnings as errors when POISE_WERROR (CI turns it on)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
option(POISE_WERROR "treat warnings as errors" OFF)
option(POISE_BUILD_TESTS "build the test suite" ON)
option(POISE_BUILD_BENCH "build the benchmarks" ON)
option(POISE_FUZZ "build the libFuzzer harnesses of tests/fuzz (clang; ./build.sh fuzz)" OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_library(poise_warnings INTERFACE)
target_compile_options(poise_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${POISE_WERROR}>:-Werror>)

include(GNUInstallDirs)
set(POISE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/poise)

add_subdirectory(lib)
add_subdirectory(tools)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(POISE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POISE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(POISE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# package config so that other projects can find_package(poise) and link poise::poise
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/poiseConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/poiseConfig.cmake INSTALL_DESTINATION ${POISE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/poiseConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/poiseConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/poiseConfigVersion.cmake DESTINATION ${POISE_INSTALL_CMAKEDIR})
install(EXPORT poiseTargets NAMESPACE poise:: DESTINATION ${POISE_INSTALL_CMAKEDIR})
