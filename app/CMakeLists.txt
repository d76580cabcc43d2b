# Executables: soccer-vision-cli (headless) and soccer-vision (the Qt GUI).
file(GLOB SV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/commands/*.cpp)
list(REMOVE_ITEM SV_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(sv_cli_commands STATIC ${SV_CLI_SOURCES})
target_include_directories(sv_cli_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sv_cli_commands PUBLIC sv_vision sv_calibration PRIVATE sv_warnings opencv_calib3d opencv_imgcodecs)

add_executable(soccer-vision-cli cli/main.cpp)
target_link_libraries(soccer-vision-cli PRIVATE sv_cli_commands sv_warnings)
if(SV_SANITIZE STREQUAL "thread")
  # The ThreadSanitizer tree runs OpenCV's parallel loops on the calling thread in both executables
  # too (the GUI tests start them as child processes): tests/support/thread_sanitizer_setup.cpp.
  target_sources(soccer-vision-cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/thread_sanitizer_setup.cpp)
endif()

if(SV_BUILD_GUI)
  add_subdirectory(gui)
endif()
