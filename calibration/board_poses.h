#pragma once
// Board poses (camera_from_board) for rendered calibration sets: views that together cover the
// image, its corners and edges included, as a careful user takes them. The poses cycle through 21
// aim points (the image centre, the 4 corners, 12 points along the edges, 4 inside). The board is
// faced towards the camera, rolled and tilted (up to max_tilt_rad about both board axes; less on
// the image border) and placed so that the point of the board matched to the aim sits on it, at
// the distance where its squares have the wanted size there (from the lens' local scale).
// Deterministic for a seed.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "calibration/board_renderer.h"

namespace sv::calibration {

// Whole-board views (chessboards, circle grids): the corner or edge of the board's quiet zone goes
// on the aim pixel, squares of ~18 px (border) or ~31 px (inside) there; the board backs off, then
// slides towards the image centre, until it is visible with its quiet zone margin_px inside the
// image (BoardRenderer::FullyVisible). Fewer than `count` poses only if no placement fits.
std::vector<Eigen::Isometry3d> PlanCalibrationPoses(const BoardRenderer& renderer, int count, uint32_t seed = 1,
                                                    double max_tilt_rad = 0.6, double margin_px = 4.0);

struct PartialPoseOptions {
  double max_tilt_rad = 0.6;        // tilt about each board axis inside the image (0.4 of it on the border); [0, 1.2]
  double border_square_px = 40.0;   // square size at an aim on the image border, px; [8, 400]
  double inside_square_px = 34.0;   // square size at an aim inside the image, px; [8, 400]
  double overhang_squares = 1.0;    // how far the board reaches past a border aim, in squares; [0, 10]
  double inset_px = 8.0;            // border aims lie this far inside the image edge, px; [0, 100]
  int min_visible_points = 12;      // a pose shows at least this many points margin_px inside; [4, 10000]
  double margin_px = 3.0;           // of the visible points from the image edge, px; [0, 100]
  bool Check(std::string* why = nullptr) const;
};

// Views of a board that may be seen in part (ChArUco): at an aim on the image border (inset_px
// inside the edge) the board covers the aim pixel and reaches `overhang_squares` past it (with the
// default 1 of a ChArUco board, its first or last row or column of inner corners lies on the aim),
// so its points come as close to the image's corners and edges as a corner can be refined; at an
// inside aim the board's centre is on it.
std::vector<Eigen::Isometry3d> PlanPartialViewPoses(const BoardRenderer& renderer, int count, uint32_t seed = 1,
                                                    const PartialPoseOptions& options = {});

}  // namespace sv::calibration
