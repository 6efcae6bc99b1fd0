# end-to-end tests of the `poise` CLI on the bundled scenes
if(TARGET poise_cli AND "io" IN_LIST POISE_MODULES)
  add_test(NAME "cli: region answers every T14/T15 case exactly"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/theory_regions.sh $<TARGET_FILE:poise_cli>
            ${PROJECT_SOURCE_DIR}/examples/theory)
  add_test(NAME "cli: bad input exits 2 with file, place, expected and found; limits; Ctrl-C"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:poise_cli> ${PROJECT_SOURCE_DIR}/examples
            ${CMAKE_CURRENT_BINARY_DIR}/bad_input_tmp)
endif()
