#pragma once
// PipelineConfig: every parameter of the pipeline in one value, read from one OpenCV FileStorage
// YAML file (docs/formats.md, "Pipeline config"). Defaults are in code; a file overrides only the
// keys it sets; unknown keys and out-of-range values are errors naming the key.
#include <filesystem>
#include <string>

#include "vision/core/result.h"
#include "vision/pipeline/hsv_range.h"

namespace sv::vision {

struct PipelineConfig {
  // The user's colour classes (tuned once per venue; the same for all lighting at one venue).
  HsvRange green{30, 90, 60, 255, 25, 255};
  HsvRange white{0, 179, 0, 70, 150, 255};
  HsvRange black{0, 179, 0, 255, 0, 45};
  bool Check(std::string* why = nullptr) const;
};

Result<PipelineConfig> ReadPipelineConfig(const std::filesystem::path& path);
Result<PipelineConfig> ParsePipelineConfig(const std::string& text, const std::string& name,
                                           const PipelineConfig& defaults = {});
std::string FormatPipelineConfig(const PipelineConfig& config);
Status WritePipelineConfig(const std::filesystem::path& path, const PipelineConfig& config);

}  // namespace sv::vision
