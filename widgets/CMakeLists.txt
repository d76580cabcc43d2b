# sv_widgets: the Qt6 layer. Widgets, table models, plots (only widgets/plots/ includes Qt Charts),
# the live frame worker, translations.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE SV_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(sv_widgets STATIC ${SV_WIDGETS_SOURCES})
target_include_directories(sv_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sv_widgets PUBLIC sv_vision sv_calibration Qt6::Widgets Qt6::Charts PRIVATE sv_warnings)
