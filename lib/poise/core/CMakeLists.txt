poise_module(core SOURCES check.cpp)
