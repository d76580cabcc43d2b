#include "calibration/board.h"

#include <opencv2/aruco/dictionary.hpp>
#include <utility>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

struct NamedDictionary {
  const char* name;
  int id;
};

constexpr NamedDictionary kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
};

// Markers a dictionary holds: its name's last number ("DICT_4X4_250" -> 250); the AprilTag and
// original sets by their sizes.
int DictionarySize(const std::string& name) {
  if (name == "DICT_ARUCO_ORIGINAL") return 1024;
  if (name == "DICT_APRILTAG_16h5") return 30;
  if (name == "DICT_APRILTAG_25h9") return 35;
  if (name == "DICT_APRILTAG_36h10") return 2320;
  if (name == "DICT_APRILTAG_36h11") return 587;
  return std::stoi(name.substr(name.rfind('_') + 1));
}

}  // namespace

const char* ToString(BoardKind kind) {
  switch (kind) {
    case BoardKind::kChessboard:
      return "chessboard";
    case BoardKind::kCircles:
      return "circles";
    case BoardKind::kAsymmetricCircles:
      return "acircles";
    case BoardKind::kCharuco:
      return "charuco";
  }
  return "?";
}

std::optional<int> ArucoDictionaryId(const std::string& name) {
  for (const NamedDictionary& d : kDictionaries)
    if (name == d.name) return d.id;
  return std::nullopt;
}

std::vector<std::string> ArucoDictionaryNames() {
  std::vector<std::string> names;
  for (const NamedDictionary& d : kDictionaries) names.emplace_back(d.name);
  return names;
}

bool BoardSpec::Check(std::string* why) const {
  const int min_side = kind == BoardKind::kCharuco ? 3 : 2;
  if (grid.width < min_side || grid.height < min_side)
    return vision::CheckFail(why, std::string("board: a ") + ToString(kind) + " needs at least " + std::to_string(min_side) + "x" +
                std::to_string(min_side) + (kind == BoardKind::kCharuco ? " squares" : " points"));
  if (grid.width > 100 || grid.height > 100) return vision::CheckFail(why, "board: more than 100 points or squares per side");
  if (!(square_size_m > 0.0 && square_size_m <= 1.0)) return vision::CheckFail(why, "square_size_m: must be in (0, 1] m");
  if (kind == BoardKind::kCharuco) {
    if (!(marker_size_m > 0.0 && marker_size_m < square_size_m))
      return vision::CheckFail(why, "marker_size_m: a ChArUco marker must be smaller than its square (0 < marker < square)");
    if (!ArucoDictionaryId(dictionary)) return vision::CheckFail(why, "dictionary: unknown ArUco dictionary '" + dictionary + "'");
    const int markers = (grid.width * grid.height) / 2;
    if (markers > DictionarySize(dictionary))
      return vision::CheckFail(why, "dictionary: " + dictionary + " holds " + std::to_string(DictionarySize(dictionary)) +
                  " markers, the board needs " + std::to_string(markers));
  } else if (marker_size_m != 0.0) {
    return vision::CheckFail(why, "marker_size_m: only ChArUco boards have markers");
  }
  return true;
}

cv::Size BoardSpec::point_grid() const {
  if (kind == BoardKind::kCharuco) return {grid.width - 1, grid.height - 1};
  return grid;
}

std::vector<cv::Point3f> BoardSpec::ObjectPoints() const {
  const cv::Size g = point_grid();
  std::vector<cv::Point3f> p;
  p.reserve(static_cast<size_t>(g.area()));
  const double s = square_size_m;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      double x = c * s, y = r * s;
      if (kind == BoardKind::kAsymmetricCircles) x = (2 * c + r % 2) * s;
      if (kind == BoardKind::kCharuco) x = (c + 1) * s, y = (r + 1) * s;
      p.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
    }
  return p;
}

cv::Rect2d BoardSpec::Outline() const {
  const double s = square_size_m;
  switch (kind) {
    case BoardKind::kChessboard:
      return {-s, -s, (grid.width + 1) * s, (grid.height + 1) * s};
    case BoardKind::kCircles:
      return {-s, -s, (grid.width + 1) * s, (grid.height + 1) * s};
    case BoardKind::kAsymmetricCircles:
      return {-s, -s, (2 * grid.width + 1) * s, (grid.height + 1) * s};
    case BoardKind::kCharuco:
      return {0, 0, grid.width * s, grid.height * s};
  }
  return {};
}

std::string BoardSpec::Name() const {
  return std::string(ToString(kind)) + ":" + std::to_string(grid.width) + "x" + std::to_string(grid.height);
}

vision::Result<BoardSpec> ParseBoardSpec(const std::string& text) {
  BoardSpec b;
  std::string size = text;
  if (const size_t colon = text.find(':'); colon != std::string::npos) {
    const std::string kind = text.substr(0, colon);
    size = text.substr(colon + 1);
    if (kind == "chessboard") b.kind = BoardKind::kChessboard;
    else if (kind == "circles") b.kind = BoardKind::kCircles;
    else if (kind == "acircles") b.kind = BoardKind::kAsymmetricCircles;
    else if (kind == "charuco") b.kind = BoardKind::kCharuco;
    else
      return vision::Error{"'" + text + "': unknown board kind '" + kind +
                           "' (expected chessboard, circles, acircles or charuco)"};
  }
  const size_t x = size.find('x');
  auto number = [](const std::string& s) {
    if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(s);
  };
  const int cols = x == std::string::npos ? -1 : number(size.substr(0, x));
  const int rows = x == std::string::npos ? -1 : number(size.substr(x + 1));
  const int min_side = b.kind == BoardKind::kCharuco ? 3 : 2;
  const char* what = b.kind == BoardKind::kChessboard ? "inner corners"
                     : b.kind == BoardKind::kCharuco  ? "squares"
                                                      : "circles";
  if (cols < min_side || rows < min_side || cols > 100 || rows > 100)
    return vision::Error{"'" + text + "': expected COLSxROWS " + what + ", each " + std::to_string(min_side) +
                         "..100 (e.g. " + (b.kind == BoardKind::kCharuco ? "charuco:7x5" : "9x6") + ")"};
  b.grid = {cols, rows};
  if (b.kind == BoardKind::kCharuco) b.marker_size_m = 0.75 * b.square_size_m;
  return b;
}

bool BoardView::complete(const BoardSpec& board) const {
  if (static_cast<int>(ids.size()) != board.point_count() || corners.size() != ids.size()) return false;
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] != static_cast<int>(i)) return false;
  return true;
}

std::vector<cv::Point3f> BoardView::ObjectPoints(const BoardSpec& board) const {
  const std::vector<cv::Point3f> all = board.ObjectPoints();
  std::vector<cv::Point3f> out;
  out.reserve(ids.size());
  for (const int id : ids) {
    SV_REQUIRE(id >= 0 && id < static_cast<int>(all.size()), name + ": point id " + std::to_string(id) + " not on the board");
    out.push_back(all[static_cast<size_t>(id)]);
  }
  return out;
}

BoardView CompleteView(std::string name, cv::Size image_size, std::vector<cv::Point2f> corners) {
  BoardView v;
  v.name = std::move(name);
  v.image_size = image_size;
  v.ids.resize(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) v.ids[i] = static_cast<int>(i);
  v.corners = std::move(corners);
  return v;
}

}  // namespace sv::calibration
