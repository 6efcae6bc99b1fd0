find_package(benchmark REQUIRED)
# one folder per module: bench/<module>/CMakeLists.txt defines bench_<name> executables
foreach(m IN LISTS POISE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
# the Python bindings' overhead (a Python script, not Google Benchmark: it times the binding against the
# C++ call made inside the same process)
if(TARGET poise_python AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
