# Project-wide warning and sanitizer flags, applied through sv_warnings (an INTERFACE target) so
# that third-party code keeps its own flags.
add_library(sv_warnings INTERFACE)
target_compile_options(sv_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sv_warnings INTERFACE -Wno-restrict)
endif()
# UBSan does not recover: any report aborts the process, so the test fails. SV_SANITIZER_BUILD is
# defined in sanitizer trees for a test that must know (one about glibc's heap reads it).
if(SV_SANITIZE STREQUAL "ON")
  set(SV_SANITIZE "address,undefined")
endif()
if(SV_SANITIZE STREQUAL "address,undefined")
  set(SV_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
elseif(SV_SANITIZE STREQUAL "thread")
  set(SV_SANITIZE_FLAGS -fsanitize=thread)
elseif(SV_SANITIZE)
  message(FATAL_ERROR "SV_SANITIZE must be OFF, address,undefined (or ON) or thread, not '${SV_SANITIZE}'")
endif()
if(SV_SANITIZE_FLAGS)
  target_compile_options(sv_warnings INTERFACE ${SV_SANITIZE_FLAGS} -fno-omit-frame-pointer)
  # Eigen falls back to its own aligned allocator under ASan (__SANITIZE_ADDRESS__), while Debian's
  # libceres was built with glibc's malloc: a matrix resized in our code and freed inside Ceres is a
  # bad free. glibc's and ASan's malloc both return 16-byte-aligned blocks on x86-64 (and Eigen
  # asserts it in this Debug tree), so the sanitizer tree uses malloc as the release build does.
  target_compile_definitions(sv_warnings INTERFACE SV_SANITIZER_BUILD=1 EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_link_options(sv_warnings INTERFACE ${SV_SANITIZE_FLAGS})
endif()
