#pragma once
// ChessboardRenderer: synthetic images of a chessboard seen through a known camera, for testing
// and demonstrating intrinsic calibration against ground truth.
//
// Every pixel is sampled on a supersampling x supersampling grid of sub-pixel points; each point is
// undistorted (the camera's per-pixel lookup table, i.e. the exact Newton-Raphson inverse of the
// paper's distortion model, interpolated), cast as a ray from the camera centre onto the board
// plane, and coloured by the square it hits. The box average of the samples is the anti-aliased
// pixel; optional Gaussian blur and noise follow. So the image is what the lens model predicts, and
// ProjectCorners() (the forward model) gives where the corners truly are.
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/chessboard.h"
#include "vision/camera/camera_model.h"
#include "vision/camera/undistortion_lut.h"

namespace sv::calibration {

struct ChessboardRenderOptions {
  int supersampling = 6;        // sub-samples per pixel side (box-filter anti-aliasing); [1, 8]
  double black = 35.0;          // grey level of the black squares; [0, 255]
  double white = 220.0;         // grey level of the white squares and the border; [0, 255], > black
  double background = 120.0;    // grey level where a ray misses the board; [0, 255]
  double border_squares = 1.0;  // white border around the squares, in squares; [0, 10]
  double blur_sigma_px = 0.8;   // Gaussian optical blur after sampling, px; 0 = none; [0, 5]
  double noise_sigma = 1.0;     // additive Gaussian noise, grey levels; 0 = none; [0, 50]
  bool Check(std::string* why = nullptr) const;
};

class ChessboardRenderer {
 public:
  // Builds the camera's undistortion table once (a few hundred ms at 640x480). Options are checked
  // (a bad field is a contract violation).
  ChessboardRenderer(const vision::CameraModel& camera, const ChessboardSpec& board,
                     const ChessboardRenderOptions& options = {});

  const vision::CameraModel& camera() const { return camera_; }
  const ChessboardSpec& board() const { return board_; }
  const ChessboardRenderOptions& options() const { return options_; }

  // 8-bit BGR image (grey) of the board at camera_from_board (maps board-frame points to the
  // camera frame, see chessboard.h); `seed` drives the noise.
  cv::Mat Render(const Eigen::Isometry3d& camera_from_board, uint32_t seed = 1) const;

  // The true pixel of every inner corner, in detection order; nullopt where a corner is behind the
  // camera or beyond the lens model.
  std::vector<std::optional<Eigen::Vector2d>> ProjectCorners(const Eigen::Isometry3d& camera_from_board) const;
  // True when every inner corner, and the outline of the squares with half a square of the white
  // border around them (the detectors' quiet zone), project inside the image at least margin_px
  // from its edge.
  bool FullyVisible(const Eigen::Isometry3d& camera_from_board, double margin_px) const;

 private:
  vision::CameraModel camera_;
  ChessboardSpec board_;
  ChessboardRenderOptions options_;
  vision::UndistortionLut lut_;
};

// `count` board poses (camera_from_board) that together cover the image, its corners and edges
// included, as a careful user takes them: the poses cycle through 21 aim points (the image
// centre, the 4 corners, 12 points along the edges, 4 inside). The board is faced towards the
// camera, rolled and tilted (up to max_tilt_rad about both board axes; less on the image border,
// where a tilted board's far corner would stick out), and placed with the matching board corner
// or edge on the aim point at the distance where its squares are ~18 px (border) or ~31 px
// (inside) there; it backs off, then slides towards the image centre, until the whole board with
// its quiet zone is visible margin_px inside the image (FullyVisible). Fewer than `count` poses
// only if no placement fits. Deterministic for a seed.
std::vector<Eigen::Isometry3d> PlanCalibrationPoses(const ChessboardRenderer& renderer, int count, uint32_t seed = 1,
                                                    double max_tilt_rad = 0.6, double margin_px = 4.0);

}  // namespace sv::calibration
