# GoogleTest suites, one executable per library folder; run through ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sv_test_support INTERFACE)
target_include_directories(sv_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sv_test_support INTERFACE
  SV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SV_SHARED_DATA_DIR="${SV_SHARED_DATA_DIR}"
  SV_CLI_PATH="$<TARGET_FILE:soccer-vision-cli>")
target_link_libraries(sv_test_support INTERFACE GTest::gtest GTest::gtest_main sv_warnings)

function(sv_add_test_suite name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARGN})
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE sv_test_support ${SV_SUITE_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${SV_SUITE_PROPERTIES})
endfunction()

set(SV_SUITE_LIBS sv_vision opencv_imgcodecs opencv_calib3d opencv_videoio)
sv_add_test_suite(sv_vision_tests ${CMAKE_CURRENT_SOURCE_DIR}/vision/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/architecture/*_test.cpp)

if(SV_SANITIZE STREQUAL "thread")
  # The ThreadSanitizer tree (scripts/sanitize.sh) builds only the frame sources' tests of sv_vision.
  sv_add_test_suite(sv_vision_io_tests ${CMAKE_CURRENT_SOURCE_DIR}/vision/io/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
endif()

file(GLOB_RECURSE SV_CALIBRATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/calibration/*_test.cpp)
if(SV_CALIBRATION_TEST_SOURCES)
  set(SV_SUITE_LIBS sv_calibration opencv_imgcodecs opencv_calib3d)
  sv_add_test_suite(sv_calibration_tests ${CMAKE_CURRENT_SOURCE_DIR}/calibration/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
endif()

# Writes the inputs scripts/sanitize.sh gives the CLI that no CLI command makes (board views, clicks).
add_executable(sv_cli_fixtures sanitizers/cli_fixtures.cpp)
target_link_libraries(sv_cli_fixtures PRIVATE sv_calibration sv_warnings opencv_imgcodecs)

set(SV_SUITE_LIBS sv_cli_commands opencv_imgcodecs)
sv_add_test_suite(sv_app_tests ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_dependencies(sv_app_tests soccer-vision-cli)

if(SV_BUILD_GUI)
  # The GUI tests (widgets/ and the main window, offscreen) have a main of their own that makes the
  # QApplication; widgets_test_support.cpp holds it.
  find_package(Qt6 REQUIRED COMPONENTS Test)
  set(SV_SUITE_LIBS sv_gui Qt6::Test opencv_imgcodecs)
  # They measure the UI thread's longest stall (at most 50 ms): each runs alone, so another test
  # process on the same cores does not stall it.
  set(SV_SUITE_PROPERTIES RUN_SERIAL TRUE)
  sv_add_test_suite(sv_widgets_tests ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/widgets/widgets_test_support.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/cli_runner.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/support/fault_injecting_source.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/thread_sanitizer_setup.cpp)
  set_target_properties(sv_widgets_tests PROPERTIES AUTOMOC ON)
  add_dependencies(sv_widgets_tests soccer-vision soccer-vision-cli)
  target_compile_definitions(sv_widgets_tests PRIVATE SV_GUI_PATH="$<TARGET_FILE:soccer-vision>")
  unset(SV_SUITE_PROPERTIES)
endif()

if(SV_BUILD_GUI)
  # The German translation is complete: lupdate over the sources finds nothing new or unfinished.
  add_test(NAME TranslationsTest.GermanIsComplete
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_translations.sh $<TARGET_FILE:Qt6::lupdate>)
endif()

# Saves that survive kill -9 (docs/robustness.md): forked children save in a loop; the test kills them.
add_library(sv_save_versions STATIC ${CMAKE_CURRENT_SOURCE_DIR}/robustness/save_versions.cpp)
target_include_directories(sv_save_versions PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sv_save_versions PUBLIC sv_calibration PRIVATE sv_warnings opencv_imgcodecs)
set(SV_SUITE_LIBS sv_save_versions)
sv_add_test_suite(sv_robustness_tests ${CMAKE_CURRENT_SOURCE_DIR}/robustness/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
