#include "calibration/board_pattern.h"

#include <cmath>

#include "vision/core/error.h"

namespace sv::calibration {

BoardPattern::BoardPattern(const BoardSpec& board)
    : board_(board), outline_(board.Outline()), s_(board.square_size_m) {
  std::string why;
  SV_REQUIRE(board.Check(&why), why);
  if (board.kind == BoardKind::kCircles || board.kind == BoardKind::kAsymmetricCircles) {
    for (const cv::Point3f& p : board.ObjectPoints()) centres_.emplace_back(p.x, p.y);
    const double d = s_ * (board.kind == BoardKind::kCircles ? kCircleDiameterRatio : kAsymmetricDiameterRatio);
    radius2_ = d * d / 4.0;
  }
  if (board.kind == BoardKind::kCharuco) {
    const auto dictionary = cv::aruco::getPredefinedDictionary(*ArucoDictionaryId(board.dictionary));
    charuco_ = cv::aruco::CharucoBoard::create(board.grid.width, board.grid.height, static_cast<float>(s_),
                                               static_cast<float>(board.marker_size_m), dictionary);
    marker_offset_ = (s_ - board.marker_size_m) / 2.0;
    marker_of_square_.assign(static_cast<size_t>(board.grid.area()), -1);
    const int bits = dictionary->markerSize;
    for (size_t i = 0; i < charuco_->objPoints.size(); ++i) {
      const cv::Point3f& tl = charuco_->objPoints[i][0];
      const int c = static_cast<int>(std::floor(tl.x / s_)), r = static_cast<int>(std::floor(tl.y / s_));
      SV_REQUIRE(c >= 0 && r >= 0 && c < board.grid.width && r < board.grid.height, "ChArUco marker off the board");
      marker_of_square_[static_cast<size_t>(r * board.grid.width + c)] = static_cast<int>(i);
      const cv::Mat code =
          cv::aruco::Dictionary::getBitsFromByteList(dictionary->bytesList.row(charuco_->ids[i]), bits);
      cv::Mat cells(bits + 2, bits + 2, CV_8U, cv::Scalar(0));
      code.copyTo(cells(cv::Rect(1, 1, bits, bits)));
      marker_cells_.push_back(cells);
    }
  }
}

double BoardPattern::Shade(double x, double y) const {
  if (!(x >= outline_.x && y >= outline_.y && x < outline_.x + outline_.width && y < outline_.y + outline_.height))
    return 1.0;
  switch (board_.kind) {
    case BoardKind::kChessboard:
      return ChessShade(x, y);
    case BoardKind::kCircles:
    case BoardKind::kAsymmetricCircles:
      return CircleShade(x, y);
    case BoardKind::kCharuco:
      return CharucoShade(x, y);
  }
  return 1.0;
}

double BoardPattern::ChessShade(double x, double y) const {
  const long cx = static_cast<long>(std::floor(x / s_)), cy = static_cast<long>(std::floor(y / s_));
  return ((cx + cy) & 1L) == 0 ? 0.0 : 1.0;  // the square at the origin's upper left (-1, -1) is black
}

double BoardPattern::CircleShade(double x, double y) const {
  // The nearest centres are those of the grid cell around (x, y); a scan is cheap enough for the
  // sizes boards have, but the grid lets it stay O(1).
  const cv::Size g = board_.grid;
  const int r = static_cast<int>(std::lround(y / s_));
  for (int dr = -1; dr <= 1; ++dr) {
    const int row = r + dr;
    if (row < 0 || row >= g.height) continue;
    const int shift = board_.kind == BoardKind::kAsymmetricCircles ? row % 2 : 0;
    const double step = board_.kind == BoardKind::kAsymmetricCircles ? 2.0 * s_ : s_;
    const int c = static_cast<int>(std::lround((x - shift * s_) / step));
    for (int dc = -1; dc <= 1; ++dc) {
      const int col = c + dc;
      if (col < 0 || col >= g.width) continue;
      const cv::Point2d& p = centres_[static_cast<size_t>(row * g.width + col)];
      if ((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y) < radius2_) return 0.0;
    }
  }
  return 1.0;
}

double BoardPattern::CharucoShade(double x, double y) const {
  const int c = static_cast<int>(std::floor(x / s_)), r = static_cast<int>(std::floor(y / s_));
  const int marker = marker_of_square_[static_cast<size_t>(r * board_.grid.width + c)];
  if (marker < 0) return 0.0;  // a black square
  const double mx = x - c * s_ - marker_offset_, my = y - r * s_ - marker_offset_;
  const double m = board_.marker_size_m;
  if (!(mx >= 0.0 && my >= 0.0 && mx < m && my < m)) return 1.0;  // the white margin around the marker
  const cv::Mat& cells = marker_cells_[static_cast<size_t>(marker)];
  const int n = cells.rows;
  const int ci = std::min(n - 1, static_cast<int>(mx / m * n)), ri = std::min(n - 1, static_cast<int>(my / m * n));
  return cells.at<uint8_t>(ri, ci) ? 1.0 : 0.0;
}

}  // namespace sv::calibration
