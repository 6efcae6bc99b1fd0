find_package(nlohmann_json 3 REQUIRED)
# scene files: the exact JSON layer, the reader, the stance builder (C++ API) and its JSON reader, the writer
poise_module(io SOURCES diagnostics.cpp json_exact.cpp scene_reader.cpp scene_writer.cpp stance_reader.cpp stance_builder.cpp result_json.cpp result_text.cpp curve_builders.cpp
  DEPS poise_stability poise_geom poise_core nlohmann_json::nlohmann_json)
