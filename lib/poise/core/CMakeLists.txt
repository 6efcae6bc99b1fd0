poise_module(core SOURCES check.cpp input_error.cpp input_file.cpp interrupt.cpp)
