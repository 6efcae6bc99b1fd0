find_package(Threads REQUIRED)
poise_module(core SOURCES check.cpp parallel.cpp input_error.cpp input_file.cpp interrupt.cpp DEPS PRIVATE Threads::Threads)
