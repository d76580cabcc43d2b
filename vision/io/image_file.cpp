#include "vision/io/image_file.h"

#include <cstdint>
#include <string>

#include "vision/core/atomic_file.h"

namespace sv::vision {
namespace {

uint32_t BigEndian32(const std::string& b, size_t at) {
  return (uint32_t{static_cast<uint8_t>(b[at])} << 24) | (uint32_t{static_cast<uint8_t>(b[at + 1])} << 16) |
         (uint32_t{static_cast<uint8_t>(b[at + 2])} << 8) | uint32_t{static_cast<uint8_t>(b[at + 3])};
}

// Whether a PNG's chunks run whole up to IEND (signature, then length, type, data, CRC each).
bool PngIsWhole(const std::string& b) {
  size_t at = 8;
  while (at + 12 <= b.size()) {
    const uint64_t end = at + 12 + uint64_t{BigEndian32(b, at)};
    if (end > b.size()) return false;
    if (b.compare(at + 4, 4, "IEND") == 0) return true;
    at = static_cast<size_t>(end);
  }
  return false;
}

// Whether a JPEG ends with its EOI marker (FF D9), allowing the zero padding some writers add.
bool JpegIsWhole(const std::string& b) {
  size_t end = b.size();
  while (end > 0 && b[end - 1] == '\0') --end;
  return end >= 4 && static_cast<uint8_t>(b[end - 2]) == 0xFF && static_cast<uint8_t>(b[end - 1]) == 0xD9;
}

}  // namespace

Result<cv::Mat> ReadImageFile(const std::filesystem::path& path, int flags) {
  auto bytes = ReadWholeFile(path);
  if (!bytes) return bytes.failure();
  const std::string& b = bytes.value();
  if (b.empty()) return Error{path.string() + ": empty file"};
  if (b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && !PngIsWhole(b))
    return Error{path.string() + ": truncated PNG (it ends before its IEND chunk)"};
  if (b.size() >= 3 && b.compare(0, 3, "\xFF\xD8\xFF") == 0 && !JpegIsWhole(b))
    return Error{path.string() + ": truncated JPEG (it ends before its EOI marker)"};
  cv::Mat image;
  try {
    image = cv::imdecode(cv::Mat(1, static_cast<int>(b.size()), CV_8U, const_cast<char*>(b.data())), flags);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) return Error{path.string() + ": cannot decode image"};
  return image;
}

}  // namespace sv::vision
