#include "calibration/board_printer.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/board_pattern.h"
#include "vision/core/atomic_file.h"
#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

uint32_t Crc32(const unsigned char* data, size_t n, uint32_t crc = 0xffffffffu) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xffu] ^ (crc >> 8);
  return crc;
}

void PutBigEndian(std::string& s, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xffu));
}

std::string Millimetres(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f mm", 1000.0 * m);
  return b;
}

}  // namespace

bool PrintOptions::Check(std::string* why) const {
  if (dpi < 50 || dpi > 1200) return vision::CheckFail(why, "dpi: must be in [50, 1200]");
  if (!(margin_mm >= 0.0 && margin_mm <= 200.0)) return vision::CheckFail(why, "margin_mm: must be in [0, 200]");
  return true;
}

PrintedBoard PrintBoard(const BoardSpec& board, const PrintOptions& options) {
  std::string why;
  SV_REQUIRE(board.Check(&why), why);
  SV_REQUIRE(options.Check(&why), why);
  const BoardPattern pattern(board);
  PrintedBoard out;
  out.px_per_m = options.dpi / 0.0254;
  const cv::Rect2d outline = board.Outline();
  const double margin_m = std::max(options.margin_mm / 1000.0, board.square_size_m);
  const double caption_m = options.caption ? 0.02 : 0.0;  // 20 mm for the text and the bar
  const int width = static_cast<int>(std::ceil((outline.width + 2 * margin_m) * out.px_per_m));
  const int height = static_cast<int>(std::ceil((outline.height + 2 * margin_m + caption_m) * out.px_per_m));
  SV_REQUIRE(width <= 20000 && height <= 20000, "the board at this dpi is over 20000 px a side");
  out.image = cv::Mat(height, width, CV_8U, cv::Scalar(255));
  // Pixel u spans board x in [x0 + u / px_per_m, x0 + (u + 1) / px_per_m], sampled at its centre.
  const double x0 = outline.x - margin_m, y0 = outline.y - margin_m;
  out.origin_px = {-x0 * out.px_per_m - 0.5, -y0 * out.px_per_m - 0.5};
  const int u0 = static_cast<int>(std::floor(margin_m * out.px_per_m)) - 1;
  const int u1 = static_cast<int>(std::ceil((margin_m + outline.width) * out.px_per_m)) + 1;
  const int v1 = static_cast<int>(std::ceil((margin_m + outline.height) * out.px_per_m)) + 1;
  for (int v = std::max(0, u0); v < std::min(height, v1); ++v) {
    uint8_t* row = out.image.ptr<uint8_t>(v);
    for (int u = std::max(0, u0); u < std::min(width, u1); ++u)
      row[u] = pattern.Shade(x0 + (u + 0.5) / out.px_per_m, y0 + (v + 0.5) / out.px_per_m) < 0.5 ? 0 : 255;
  }
  out.caption = board.Name() + ", " + (board.kind == BoardKind::kCircles || board.kind == BoardKind::kAsymmetricCircles
                                           ? "spacing " + Millimetres(board.square_size_m)
                                           : "square " + Millimetres(board.square_size_m));
  if (board.kind == BoardKind::kCharuco) out.caption += ", marker " + Millimetres(board.marker_size_m) + ", " + board.dictionary;
  out.caption += "; print at " + std::to_string(options.dpi) + " dpi, 100 %; the bar is 50 mm";
  if (options.caption) {
    const double mm = out.px_per_m / 1000.0;
    const int top = static_cast<int>(std::lround((2 * margin_m + outline.height) * out.px_per_m));
    const int left = static_cast<int>(std::lround(margin_m * out.px_per_m));
    const double scale = 3.0 * mm / 22.0;  // Hershey simplex capitals are ~22 units tall at scale 1
    const int thickness = std::max(1, static_cast<int>(std::lround(0.3 * mm)));
    cv::putText(out.image, out.caption, cv::Point(left, top + static_cast<int>(4 * mm)), cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(0), thickness, cv::LINE_AA);
    const int bar_y = top + static_cast<int>(8 * mm);
    cv::rectangle(out.image, cv::Point(left, bar_y), cv::Point(left + static_cast<int>(std::lround(50 * mm)) - 1,
                                                               bar_y + static_cast<int>(std::lround(2 * mm))),
                  cv::Scalar(0), cv::FILLED);
  }
  return out;
}

std::string EncodeBoardPng(const PrintedBoard& board, int dpi) {
  std::vector<unsigned char> png;
  cv::imencode(".png", board.image, png);
  // The pHYs chunk right after IHDR (8 bytes signature + 25 bytes IHDR chunk): pixels per metre.
  const uint32_t ppm = static_cast<uint32_t>(std::lround(dpi / 0.0254));
  std::string chunk;
  PutBigEndian(chunk, 9);
  chunk += "pHYs";
  PutBigEndian(chunk, ppm);
  PutBigEndian(chunk, ppm);
  chunk.push_back(1);  // unit: metre
  PutBigEndian(chunk, Crc32(reinterpret_cast<const unsigned char*>(chunk.data()) + 4, chunk.size() - 4) ^ 0xffffffffu);
  std::string out(png.begin(), png.end());
  out.insert(33, chunk);
  return out;
}

vision::Status WriteBoardPng(const std::filesystem::path& path, const PrintedBoard& board, int dpi) {
  return vision::WriteFileAtomically(path, EncodeBoardPng(board, dpi));
}

}  // namespace sv::calibration
