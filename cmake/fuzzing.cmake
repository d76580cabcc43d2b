# SV_BUILD_FUZZERS: the libFuzzer harnesses of the parsers (tests/fuzz/), clang only, in a tree of
# their own (scripts/fuzz.sh uses build-fuzz/). Everything in that tree is compiled with the
# fuzzer's coverage instrumentation, AddressSanitizer and UBSan; a UBSan report aborts, so libFuzzer
# counts it as a crash and keeps the input.
if(SV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SV_BUILD_FUZZERS needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Build type Fuzz (what scripts/fuzz.sh configures): no optimisation, line tables for the stack
  # traces: chosen for compile time (the whole of vision/ and calibration/ is built), the parsers
  # being cheap to run either way.
  set(CMAKE_CXX_FLAGS_FUZZ "-O0 -gline-tables-only")
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
