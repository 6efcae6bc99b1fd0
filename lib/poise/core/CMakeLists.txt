find_package(Threads REQUIRED)
poise_module(core SOURCES check.cpp parallel.cpp DEPS PRIVATE Threads::Threads)
