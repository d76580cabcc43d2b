# sv_vision: camera model and lookup tables, projection, kinematics, frame sources, the pipeline and
# its detectors, the synthetic renderer and the evaluator. Qt-free (OpenCV, Eigen, Ceres only).
file(GLOB_RECURSE SV_VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sv_vision STATIC ${SV_VISION_SOURCES})
target_include_directories(sv_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sv_vision
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_videoio
  PRIVATE sv_warnings opencv_imgcodecs opencv_calib3d opencv_objdetect)
target_compile_definitions(sv_vision PUBLIC SV_RESOURCES_DIR="${SV_RESOURCES_DIR}")
# The Hough transform must round exactly as cv::HoughLinesP does: no fused multiply-add.
set_source_files_properties(detectors/probabilistic_hough.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
