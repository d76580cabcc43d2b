# Project-wide warning and sanitizer flags, applied through sv_warnings (an INTERFACE target) so
# that third-party code keeps its own flags.
add_library(sv_warnings INTERFACE)
target_compile_options(sv_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sv_warnings INTERFACE -Wno-restrict)
endif()
if(SV_SANITIZE)
  target_compile_options(sv_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(sv_warnings INTERFACE -fsanitize=address,undefined)
endif()
