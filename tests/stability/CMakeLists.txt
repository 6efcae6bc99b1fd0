# the module's tests, plus the test-only reference engines in reference/ (a library the tools tests and the
# benchmarks link too); the scene-file comparison needs the io module
add_library(poise_stability_reference STATIC ${CMAKE_CURRENT_SOURCE_DIR}/reference/subset_stability_at.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/pair_equilibrium_region.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/status_enumeration.cpp)
target_link_libraries(poise_stability_reference PUBLIC poise::stability PRIVATE poise_warnings)
target_include_directories(poise_stability_reference PUBLIC ${PROJECT_SOURCE_DIR}/tests)
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(_deps poise_stability_reference)
if("io" IN_LIST POISE_MODULES)
  list(APPEND _deps poise::io)
else()
  list(REMOVE_ITEM _srcs ${CMAKE_CURRENT_SOURCE_DIR}/reference_comparison.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/equilibrium_algebraic_output.cpp)
endif()
poise_test(stability SOURCES ${_srcs} DEPS ${_deps})
