# helper used by every module's CMakeLists.txt
function(poise_module name)
  cmake_parse_arguments(PM "" "" "SOURCES;DEPS" ${ARGN})
  add_library(poise_${name} STATIC ${PM_SOURCES})
  add_library(poise::${name} ALIAS poise_${name})
  set_target_properties(poise_${name} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(poise_${name} PUBLIC cxx_std_17)
  target_include_directories(poise_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(poise_${name} PUBLIC ${PM_DEPS} PRIVATE $<BUILD_INTERFACE:poise_warnings>)
  install(TARGETS poise_${name} EXPORT poiseTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/poise/${name} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/poise
    FILES_MATCHING PATTERN "*.hpp")
endfunction()

# one target per module under lib/poise/<module>/ (its CMakeLists.txt defines poise_<module> and the alias
# poise::<module>); each module is the only place where its third-party dependency is linked
set(POISE_ALL_MODULES core geom stability io dyn gait ctrl sim viz)
set(POISE_MODULES "")
# developers working on one module may skip others' unfinished ones: -DPOISE_SKIP_MODULES="gait;dyn"
set(POISE_SKIP_MODULES "" CACHE STRING "modules not to build (development only)")
foreach(m IN LISTS POISE_ALL_MODULES)
  if(m IN_LIST POISE_SKIP_MODULES)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/poise/${m}/CMakeLists.txt)
    add_subdirectory(poise/${m})
    list(APPEND POISE_MODULES ${m})
  endif()
endforeach()
set(POISE_MODULES ${POISE_MODULES} PARENT_SCOPE)

# umbrella target
add_library(poise_poise INTERFACE)
add_library(poise::poise ALIAS poise_poise)
set_target_properties(poise_poise PROPERTIES EXPORT_NAME poise)
foreach(m IN LISTS POISE_MODULES)
  target_link_libraries(poise_poise INTERFACE poise_${m})
endforeach()
install(TARGETS poise_poise EXPORT poiseTargets)

