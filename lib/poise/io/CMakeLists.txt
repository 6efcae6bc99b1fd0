find_package(nlohmann_json 3 REQUIRED)
# scene.hpp is header-only and owned by stability/; link poise_stability once that module exists (it is
# added after io/ in lib/CMakeLists.txt, so test for its CMakeLists.txt rather than for the target)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../stability/CMakeLists.txt)
  set(_poise_io_scene_dep poise_stability)
else()
  set(_poise_io_scene_dep poise_geom)
endif()
poise_module(io SOURCES json_exact.cpp scene_reader.cpp scene_writer.cpp
  DEPS ${_poise_io_scene_dep} poise_geom poise_core nlohmann_json::nlohmann_json)
