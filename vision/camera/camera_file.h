#pragma once
// Camera files.
//  - Canonical: OpenCV FileStorage YAML in the layout of OpenCV's calibration sample
//    (image_width, image_height, camera_matrix, distortion_coefficients, and the calibration's
//    board_width, board_height, square_size, avg_reprojection_error, per_view_reprojection_errors),
//    plus `distortion_model` (rational | plumb_bob | fisheye; absent means rational).
//  - ROS camera_info YAML (camera_calibration_parsers' layout) is read too, and written as an
//    export (PyYAML cannot read the `%YAML:1.0` / `!!opencv-matrix` of the canonical file).
// Every error names the file and the field. Writes are atomic.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vision/camera/camera_model.h"
#include "vision/core/result.h"

namespace sv::vision {

// What a chessboard calibration adds to the camera file; all optional.
struct CalibrationRecord {
  std::string calibration_time;                 // free text, e.g. "2026-12-13 10:42:00"
  std::optional<int> board_width, board_height;  // the board's grid (chessboard: inner corners; see board_kind)
  std::optional<double> square_size;             // m (circle grids: the spacing)
  std::string board_kind;                        // "chessboard", "circles", "acircles", "charuco"; empty: not recorded
  std::optional<double> marker_size;             // ChArUco: marker side, m
  std::string dictionary;                        // ChArUco: ArUco dictionary name
  std::optional<double> aspect_ratio;            // fx/fy when it was fixed
  std::optional<double> avg_reprojection_error;  // px (RMS)
  std::vector<double> per_view_reprojection_errors;  // px
  std::optional<int> nr_of_frames;
};

enum class CameraFileFormat { kOpenCv, kRosCameraInfo };

struct CameraFile {
  CameraModel camera;
  CalibrationRecord record;
  CameraFileFormat format = CameraFileFormat::kOpenCv;
};

Result<CameraFile> ReadCameraFile(const std::filesystem::path& path);
// The same, from text (`name` stands in for the file name in messages).
Result<CameraFile> ParseCameraFile(const std::string& text, const std::string& name);

std::string FormatOpenCvCameraFile(const CameraModel& camera, const CalibrationRecord& record = {});
Status WriteCameraFile(const std::filesystem::path& path, const CameraModel& camera,
                       const CalibrationRecord& record = {});

std::string FormatRosCameraInfo(const CameraModel& camera, const std::string& camera_name = "camera");
Status WriteRosCameraInfo(const std::filesystem::path& path, const CameraModel& camera,
                          const std::string& camera_name = "camera");

// "rational" | "plumb_bob" | "fisheye" for a model and its coefficient count.
std::string DistortionModelName(const CameraModel& camera);

}  // namespace sv::vision
