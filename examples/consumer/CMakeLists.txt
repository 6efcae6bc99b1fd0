# A separate project that uses an installed poise to certify a design in its own test suite:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<poise install prefix>
#   cmake --build build-consumer && ctest --test-dir build-consumer --output-on-failure
cmake_minimum_required(VERSION 3.25)
project(poise_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(poise 0.1 REQUIRED)
find_package(Catch2 2 REQUIRED)
message(STATUS "poise found in ${poise_DIR}")
# the installed-package test passes the prefix it installed to: make sure that is the poise found
if(DEFINED EXPECTED_POISE_DIR AND NOT poise_DIR STREQUAL EXPECTED_POISE_DIR)
  message(FATAL_ERROR "expected poise from ${EXPECTED_POISE_DIR}, found ${poise_DIR}")
endif()

enable_testing()
add_executable(design_test design_test.cpp)
target_link_libraries(design_test PRIVATE poise::poise Catch2::Catch2)
target_compile_definitions(design_test PRIVATE DESIGN_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# one ctest test per certificate
add_test(NAME "biped stance is stable over its CG box" COMMAND design_test "[stance]")
add_test(NAME "a CG box reaching past the toe is rejected" COMMAND design_test "[rejected]")
add_test(NAME "the stance built in C++ is the same design" COMMAND design_test "[builder]")
