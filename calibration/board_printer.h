#pragma once
// A printable board at true size: the board's pattern (board_pattern.h, the same one the detectors
// and the renderer use) drawn at `dpi` pixels per inch, each pixel's centre sampled, with a white
// margin around it (at least one square, the chessboard detectors' quiet zone) and a caption in the
// bottom margin stating the board, its square size in mm, the dpi to print at, and a 50 mm scale bar
// to check the print with a ruler. The PNG carries the dpi (its pHYs chunk), so printing at 100 %
// gives the true size.
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

#include "calibration/board.h"
#include "vision/core/result.h"

namespace sv::calibration {

struct PrintOptions {
  int dpi = 300;            // pixels per inch; [50, 1200]
  double margin_mm = 10.0;  // white paper around the pattern, mm (at least one square); [0, 200]
  bool caption = true;      // the text and the scale bar under the board
  bool Check(std::string* why = nullptr) const;
};

struct PrintedBoard {
  cv::Mat image;             // 8-bit grey
  double px_per_m = 0.0;     // dpi / 0.0254
  cv::Point2d origin_px;     // where the board frame's origin is in the image, px (pixel centres at integers)
  std::string caption;       // the text in the margin
};

// The board must pass Check() and the image stay under 20000 px a side (contract: a 1 m board at
// 500 dpi).
PrintedBoard PrintBoard(const BoardSpec& board, const PrintOptions& options = {});
// The PNG with its pHYs chunk, written atomically; the error names the file.
vision::Status WriteBoardPng(const std::filesystem::path& path, const PrintedBoard& board, int dpi);
// The PNG bytes (what WriteBoardPng writes).
std::string EncodeBoardPng(const PrintedBoard& board, int dpi);

}  // namespace sv::calibration
