set(CMAKE_AUTOMOC ON)
add_executable(soccer-vision main.cpp main_window.cpp main_window.h)
target_link_libraries(soccer-vision PRIVATE sv_widgets sv_warnings)
target_include_directories(soccer-vision PRIVATE ${PROJECT_SOURCE_DIR})
qt_add_translations(soccer-vision
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/soccer_vision_de.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)
