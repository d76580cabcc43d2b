# libFuzzer harnesses, one per parser of outside data (built with SV_BUILD_FUZZERS; run by
# scripts/fuzz.sh from the seed corpora in corpus/<harness>/).
add_library(sv_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(sv_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sv_fuzz_support PRIVATE sv_warnings)

set(SV_FUZZERS)
function(sv_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sv_fuzz_support sv_warnings ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(SV_FUZZERS ${SV_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

sv_add_fuzzer(camera_file_fuzzer sv_vision)
sv_add_fuzzer(pipeline_config_fuzzer sv_vision)
sv_add_fuzzer(robot_config_fuzzer sv_vision)
sv_add_fuzzer(field_file_fuzzer sv_vision)
sv_add_fuzzer(ball_model_fuzzer sv_vision)
sv_add_fuzzer(recording_fuzzer sv_vision)
sv_add_fuzzer(ground_truth_fuzzer sv_vision)
sv_add_fuzzer(detections_fuzzer sv_vision)
sv_add_fuzzer(correspondence_file_fuzzer sv_calibration)
sv_add_fuzzer(sample_set_fuzzer sv_calibration)
# `cmake --build build-fuzz --target fuzzers` builds them all (and only what they need).
add_custom_target(fuzzers DEPENDS ${SV_FUZZERS})
