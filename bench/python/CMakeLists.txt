# build/bench/python/bench_python: runs bench_python.py with the bindings on the path (build.sh bench runs it)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bench_python CONTENT
"#!/bin/sh\nPYTHONPATH=${POISE_PYTHON_DIR} exec ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py \"$@\"\n"
FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
