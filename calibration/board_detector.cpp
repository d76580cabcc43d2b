#include "calibration/board_detector.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

#include "calibration/chessboard_detector.h"
#include "vision/core/check_fail.h"
#include "vision/core/error.h"
#include "vision/io/image_file.h"

namespace sv::calibration {
namespace {

std::string SizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::optional<std::vector<cv::Point2f>> FindCircles(const cv::Mat& grey, const BoardSpec& board) {
  // The blob detector's defaults stop at 5000 px^2 (80 px across): a grid held close is larger.
  cv::SimpleBlobDetector::Params params;
  params.minArea = 10;
  params.maxArea = static_cast<float>(grey.total()) / 8.0f;
  const cv::Ptr<cv::FeatureDetector> blobs = cv::SimpleBlobDetector::create(params);
  const int flags = board.kind == BoardKind::kCircles ? cv::CALIB_CB_SYMMETRIC_GRID : cv::CALIB_CB_ASYMMETRIC_GRID;
  std::vector<cv::Point2f> centres;
  if (!cv::findCirclesGrid(grey, board.grid, centres, flags, blobs) || static_cast<int>(centres.size()) != board.point_count())
    return std::nullopt;
  // findCirclesGrid can return a centre where no circle is (seen on rendered views: 12 px off, on
  // white paper): every centre must be darker than the middle of the grey levels around it.
  const double spacing = cv::norm(centres[0] - centres[1]);
  const int r = std::max(2, static_cast<int>(0.5 * spacing));
  for (const cv::Point2f& c : centres) {
    const cv::Rect around = cv::Rect(static_cast<int>(c.x) - r, static_cast<int>(c.y) - r, 2 * r + 1, 2 * r + 1) &
                            cv::Rect(0, 0, grey.cols, grey.rows);
    if (around.empty()) return std::nullopt;
    double lo = 0, hi = 0;
    cv::minMaxLoc(grey(around), &lo, &hi);
    const int u = std::clamp(static_cast<int>(std::lround(c.x)), 0, grey.cols - 1);
    const int v = std::clamp(static_cast<int>(std::lround(c.y)), 0, grey.rows - 1);
    if (grey.at<uint8_t>(v, u) > 0.5 * (lo + hi)) return std::nullopt;
  }
  return centres;
}

}  // namespace

const char* ToString(ViewStatus status) {
  switch (status) {
    case ViewStatus::kFound:
      return "found";
    case ViewStatus::kUnreadable:
      return "unreadable";
    case ViewStatus::kWrongSize:
      return "wrong size";
    case ViewStatus::kNoBoard:
      return "no board";
  }
  return "?";
}

bool DetectionOptions::Check(std::string* why) const {
  if (!sector_based && !classic_fallback) return vision::CheckFail(why, "sector_based/classic_fallback: enable at least one detector");
  if (max_subpix_half_window_px < 1 || max_subpix_half_window_px > 30)
    return vision::CheckFail(why, "max_subpix_half_window_px: must be in [1, 30]");
  return charuco.Check(why);
}

ViewDetection DetectBoard(const cv::Mat& image, const std::string& name, const BoardPattern& pattern,
                          const DetectionOptions& options, std::optional<cv::Size> expected_size,
                          const vision::CameraModel* lens) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  const BoardSpec& board = pattern.board();
  ViewDetection d;
  d.view.name = name;
  d.view.image_size = image.size();
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    d.status = ViewStatus::kUnreadable;
    d.why = "not an 8-bit grey or colour image";
    return d;
  }
  if (expected_size && image.size() != *expected_size) {
    d.status = ViewStatus::kWrongSize;
    d.why = "image is " + SizeText(image.size()) + ", the other views are " + SizeText(*expected_size);
    return d;
  }
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;

  switch (board.kind) {
    case BoardKind::kChessboard:
      if (auto c = FindChessboard(grey, board.grid, options)) {
        d.status = ViewStatus::kFound;
        d.method = c->method;
        d.view = CompleteView(name, image.size(), std::move(c->corners));
        return d;
      }
      d.why = "no " + SizeText(board.grid) + " chessboard (inner corners) found";
      break;
    case BoardKind::kCircles:
    case BoardKind::kAsymmetricCircles:
      if (auto c = FindCircles(grey, board)) {
        d.status = ViewStatus::kFound;
        d.method = "circle grid";
        d.view = CompleteView(name, image.size(), std::move(*c));
        return d;
      }
      d.why = "no " + SizeText(board.grid) + (board.kind == BoardKind::kCircles ? " circle grid" : " asymmetric circle grid") +
              " found";
      break;
    case BoardKind::kCharuco: {
      const vision::CameraModel* through = lens && lens->image_size() == grey.size() ? lens : nullptr;
      CharucoDetection c = DetectCharuco(grey, pattern, options.charuco, through);
      d.markers = std::move(c.marker_corners);
      d.method = c.method;
      if (!c.ids.empty()) {
        d.status = ViewStatus::kFound;
        d.view.corners = std::move(c.corners);
        d.view.ids = std::move(c.ids);
        return d;
      }
      d.why = c.marker_ids.empty() ? "no marker of the " + SizeText(board.grid) + " ChArUco board found"
                                   : "too few ChArUco corners found (" + std::to_string(c.marker_ids.size()) +
                                         " markers; at least " + std::to_string(options.charuco.min_corners) + " corners needed)";
      break;
    }
  }
  d.status = ViewStatus::kNoBoard;
  return d;
}

ViewDetection DetectBoardFile(const std::filesystem::path& path, const BoardPattern& pattern,
                              const DetectionOptions& options, std::optional<cv::Size> expected_size,
                              const vision::CameraModel* lens, cv::Mat* grey_out) {
  ViewDetection d;
  d.view.name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    d.status = ViewStatus::kUnreadable;
    d.why = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return d;
  }
  auto read = vision::ReadImageFile(path, cv::IMREAD_GRAYSCALE);
  if (!read) {
    d.status = ViewStatus::kUnreadable;
    // The reason without the path, which the view's name already gives.
    const std::string prefix = path.string() + ": ";
    d.why = read.error().rfind(prefix, 0) == 0 ? read.error().substr(prefix.size()) : read.error();
    return d;
  }
  cv::Mat image = std::move(read).value();
  if (grey_out) *grey_out = image;
  return DetectBoard(image, path.string(), pattern, options, expected_size, lens);
}

}  // namespace sv::calibration
