find_package(Threads REQUIRED)
# nlohmann-json is public: spec_reader.hpp (the walker and push spec readers' checks) takes its documents
find_package(nlohmann_json 3 REQUIRED)
poise_module(core SOURCES check.cpp parallel.cpp input_error.cpp input_file.cpp interrupt.cpp spec_reader.cpp
  DEPS nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
