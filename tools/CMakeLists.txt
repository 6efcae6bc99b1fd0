add_subdirectory(poise)
