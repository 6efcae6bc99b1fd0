find_package(benchmark REQUIRED)
# one folder per module: bench/<module>/CMakeLists.txt defines bench_<name> executables
foreach(m IN LISTS POISE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
