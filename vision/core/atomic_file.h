#pragma once
// Atomic saves (DESIGN.md, convention 12): the content is written to a temporary file beside the
// target, flushed to disk, then renamed over the target, so a crash or a full disk never leaves a
// half-written calibration behind; the previous file stays intact on any failure.
#include <filesystem>
#include <string_view>

#include "vision/core/result.h"

namespace sv::vision {

Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; the error names the file and says why it could not be read.
Result<std::string> ReadWholeFile(const std::filesystem::path& path);

}  // namespace sv::vision
