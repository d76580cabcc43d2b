# The GUI: sv_gui (the main window that assembles the workbench; a library so tests can drive it)
# and the soccer-vision executable. The German translation covers widgets/ and app/gui/ and is
# compiled into sv_gui; scripts/check_translations.sh (a test) fails when a string is unfinished.
set(CMAKE_AUTOMOC ON)
add_library(sv_gui STATIC main_window.cpp main_window.h)
target_link_libraries(sv_gui PUBLIC sv_widgets PRIVATE sv_warnings)
target_include_directories(sv_gui PUBLIC ${PROJECT_SOURCE_DIR})

file(GLOB_RECURSE SV_TRANSLATED_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(SV_TRANSLATED_SOURCES ${SV_TRANSLATED_SOURCES} PARENT_SCOPE)
qt_add_translations(sv_gui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/soccer_vision_de.ts
  SOURCES ${SV_TRANSLATED_SOURCES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)

add_executable(soccer-vision main.cpp)
target_link_libraries(soccer-vision PRIVATE sv_gui sv_warnings)
if(SV_SANITIZE STREQUAL "thread")
  # As soccer-vision-cli (app/CMakeLists.txt): OpenCV's loops on the calling thread under TSan.
  target_sources(soccer-vision PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/thread_sanitizer_setup.cpp)
endif()
