#pragma once
// BoardRenderer: synthetic images of a calibration board (any BoardKind: chessboard, circle grids,
// ChArUco with its markers) seen through a known camera, for testing and demonstrating intrinsic
// calibration against ground truth.
//
// Every pixel is sampled on a supersampling x supersampling grid of sub-pixel points; each point is
// undistorted (the camera's per-pixel lookup table, i.e. the exact Newton-Raphson inverse of the
// paper's distortion model, interpolated), cast as a ray from the camera centre onto the board
// plane, and shaded by the board's pattern there (board_pattern.h), with a white border around the
// pattern and a grey background beyond. The box average of the samples is the anti-aliased pixel;
// optional Gaussian blur and noise follow. So the image is what the lens model predicts, and
// ProjectPoints() (the forward model) gives where the board's points truly are.
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/board.h"
#include "calibration/board_pattern.h"
#include "vision/camera/camera_model.h"
#include "vision/camera/undistortion_lut.h"

namespace sv::calibration {

struct BoardRenderOptions {
  int supersampling = 6;        // sub-samples per pixel side (box-filter anti-aliasing); [1, 8]
  double black = 35.0;          // grey level of black print; [0, 255]
  double white = 220.0;         // grey level of the white paper; [0, 255], > black
  double background = 120.0;    // grey level where a ray misses the board; [0, 255]
  double border_squares = 1.0;  // white paper around the pattern's outline, in squares (spacings); [0, 10]
  double blur_sigma_px = 0.8;   // Gaussian optical blur after sampling, px; 0 = none; [0, 5]
  double noise_sigma = 1.0;     // additive Gaussian noise, grey levels; 0 = none; [0, 50]
  bool Check(std::string* why = nullptr) const;
};

class BoardRenderer {
 public:
  // Builds the camera's undistortion table once (a few hundred ms at 640x480). The board and the
  // options are checked (a bad field is a contract violation).
  BoardRenderer(const vision::CameraModel& camera, const BoardSpec& board, const BoardRenderOptions& options = {});

  const vision::CameraModel& camera() const { return camera_; }
  const BoardSpec& board() const { return pattern_.board(); }
  const BoardRenderOptions& options() const { return options_; }

  // 8-bit BGR image (grey) of the board at camera_from_board (maps board-frame points to the
  // camera frame, see board.h); `seed` drives the noise.
  cv::Mat Render(const Eigen::Isometry3d& camera_from_board, uint32_t seed = 1) const;

  // The true pixel of every board point, in id order; nullopt where a point is behind the camera
  // or beyond the lens model.
  std::vector<std::optional<Eigen::Vector2d>> ProjectPoints(const Eigen::Isometry3d& camera_from_board) const;
  // The ids of the points that project inside the image at least margin_px from its edge.
  std::vector<int> VisiblePoints(const Eigen::Isometry3d& camera_from_board, double margin_px) const;
  // True when every point, and the pattern's outline with half a square of the white border around
  // it (the detectors' quiet zone), project inside the image at least margin_px from its edge.
  bool FullyVisible(const Eigen::Isometry3d& camera_from_board, double margin_px) const;

 private:
  vision::CameraModel camera_;
  BoardPattern pattern_;
  BoardRenderOptions options_;
  vision::UndistortionLut lut_;
};

}  // namespace sv::calibration
