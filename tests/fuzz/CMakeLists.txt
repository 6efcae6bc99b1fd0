# libFuzzer harnesses, one per reader (./build.sh fuzz builds them with clang, ASan+UBSan, into build-fuzz/).
# Configured only with -DPOISE_FUZZ=ON and a clang compiler; every poise library is then built with
# -fsanitize=fuzzer-no-link (coverage) by the flags build.sh passes.
function(poise_fuzzer name)
  cmake_parse_arguments(PF "" "" "DEPS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${PF_DEPS} poise_warnings)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

poise_fuzzer(scene DEPS poise::io)
poise_fuzzer(walker_spec DEPS poise::gait)
poise_fuzzer(dh_json DEPS poise::dyn)
poise_fuzzer(urdf DEPS poise::dyn)
if(TARGET poise::sim)
  poise_fuzzer(push_spec DEPS poise::sim)
  target_compile_definitions(fuzz_push_spec PRIVATE POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
