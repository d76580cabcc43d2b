# sv_calibration: chessboard intrinsics, kinematic calibration (hill-climbing and Ceres), sample
# sets, cascade training. Qt-free.
file(GLOB_RECURSE SV_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SV_CALIBRATION_SOURCES)
  add_library(sv_calibration STATIC ${SV_CALIBRATION_SOURCES})
else()
  add_library(sv_calibration INTERFACE)
endif()
if(SV_CALIBRATION_SOURCES)
  target_link_libraries(sv_calibration PUBLIC sv_vision Ceres::ceres opencv_calib3d opencv_aruco PRIVATE sv_warnings opencv_imgcodecs opencv_ml)
else()
  target_link_libraries(sv_calibration INTERFACE sv_vision)
endif()
