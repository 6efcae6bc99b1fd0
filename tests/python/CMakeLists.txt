# pytest suite of the Python bindings, one ctest test per file (run with the interpreter the module is built
# for; its numpy/pytest are Debian packages)
if(NOT TARGET poise_python)
  return()
endif()
file(GLOB POISE_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t IN LISTS POISE_PYTESTS)
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME "python: ${name}" COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("python: ${name}" PROPERTIES ENVIRONMENT
    "PYTHONPATH=${POISE_PYTHON_DIR};POISE_CLI=$<TARGET_FILE:poise_cli>;POISE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()

# the examples in examples/python run as tests too (the design suite under pytest, the scripts to completion)
set(_ex ${PROJECT_SOURCE_DIR}/examples/python)
add_test(NAME "python: example test_design" COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
         ${_ex}/test_design.py WORKING_DIRECTORY ${_ex})
add_test(NAME "python: example stairs_cg_map" COMMAND ${Python3_EXECUTABLE} ${_ex}/stairs_cg_map.py
         ${POISE_PYTHON_DIR}/stairs_cg_map.png)
add_test(NAME "python: example biped_torques" COMMAND ${Python3_EXECUTABLE} ${_ex}/biped_torques.py)
set_tests_properties("python: example test_design" "python: example stairs_cg_map" "python: example biped_torques"
  PROPERTIES ENVIRONMENT "PYTHONPATH=${POISE_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
