# Python bindings: the package poise (poise/__init__.py + the extension poise._core) in build/python/.
# Debian's interpreter by default (its numpy/pytest/matplotlib are Debian packages); override with
# -DPython3_EXECUTABLE=...
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(POISE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
pybind11_add_module(poise_python NO_EXTRAS module.cpp statics.cpp dynamics.cpp)
target_link_libraries(poise_python PRIVATE poise_io poise_stability poise_dyn poise_gait poise_warnings)
set_target_properties(poise_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${POISE_PYTHON_DIR}/poise)
# push recovery needs the MuJoCo plant (module sim)
if(TARGET poise_sim)
  target_sources(poise_python PRIVATE push.cpp)
  target_link_libraries(poise_python PRIVATE poise_sim)
  target_compile_definitions(poise_python PRIVATE POISE_PYTHON_PUSH)
endif()
# the pure-Python layer next to the extension (copied whenever it changes, so edits reach build/python)
add_custom_command(OUTPUT ${POISE_PYTHON_DIR}/poise/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/poise/__init__.py ${POISE_PYTHON_DIR}/poise/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/poise/__init__.py)
add_custom_target(poise_python_files ALL DEPENDS ${POISE_PYTHON_DIR}/poise/__init__.py)
add_dependencies(poise_python poise_python_files)

# install into the prefix's Python path (lib/python3.X/site-packages, or dist-packages on Debian's layout)
if(NOT DEFINED POISE_PYTHON_INSTALL_DIR)
  # Debian's python3 searches <prefix>/lib/python3.X/dist-packages (/usr/local included), others site-packages
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sys, sysconfig; v = sys.version_info; d = 'dist' if 'dist-packages' in sysconfig.get_path('platlib') else 'site'; print(f'lib/python{v.major}.{v.minor}/{d}-packages')"
    OUTPUT_VARIABLE _py_rel OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(POISE_PYTHON_INSTALL_DIR ${_py_rel} CACHE PATH "install directory of the Python package, relative to the prefix")
endif()
install(TARGETS poise_python LIBRARY DESTINATION ${POISE_PYTHON_INSTALL_DIR}/poise)
install(FILES poise/__init__.py DESTINATION ${POISE_PYTHON_INSTALL_DIR}/poise)
