#pragma once
// Reading one image file. cv::imread hands a truncated PNG to libpng, which prints "libpng error"
// on stderr before failing, and decodes a truncated JPEG with a grey remainder after a libjpeg
// warning on stderr. ReadImageFile checks first that a PNG ends with its IEND chunk and a JPEG
// with its EOI marker, and says what is wrong instead.
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "vision/core/result.h"

namespace sv::vision {

// The image at `path` decoded with cv::imdecode `flags`. The error names the file and says why:
// no such file, a folder, empty, truncated (PNG, JPEG), or not decodable.
Result<cv::Mat> ReadImageFile(const std::filesystem::path& path, int flags = cv::IMREAD_COLOR);

}  // namespace sv::vision
