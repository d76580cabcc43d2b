#include "calibration/chessboard.h"

namespace sv::calibration {

bool ChessboardSpec::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (inner_corners.width < 2 || inner_corners.height < 2) return fail("board: needs at least 2x2 inner corners");
  if (inner_corners.width > 100 || inner_corners.height > 100)
    return fail("board: more than 100 inner corners per side");
  if (!(square_size_m > 0.0 && square_size_m <= 1.0)) return fail("square_size_m: must be in (0, 1] m");
  return true;
}

std::vector<cv::Point3f> ChessboardSpec::ObjectPoints() const {
  std::vector<cv::Point3f> p;
  p.reserve(static_cast<size_t>(corner_count()));
  for (int r = 0; r < inner_corners.height; ++r)
    for (int c = 0; c < inner_corners.width; ++c)
      p.emplace_back(static_cast<float>(c * square_size_m), static_cast<float>(r * square_size_m), 0.0f);
  return p;
}

}  // namespace sv::calibration
