#pragma once
// One pipeline per image size, for inputs whose frames come in sizes no calibration covers (foreign
// image folders): the given camera where the size is its own, else a pinhole stand-in of the given
// horizontal field of view. Pipelines are built on first use (their lookup tables take a while) and
// kept. Not thread-safe: one caller thread (the CLI's loop, the GUI's worker).
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "vision/camera/camera.h"
#include "vision/pipeline/pipeline.h"

namespace sv::vision {

class PipelinesBySize {
 public:
  PipelinesBySize(std::optional<CameraModel> camera, PipelineConfig config, double stand_in_hfov_rad);

  // The pipeline for frames of `size`.
  const Pipeline& For(cv::Size size);
  // From now on every pipeline runs with `config` (already checked). The cameras and their lookup
  // tables are kept: this is cheap.
  void SetConfig(PipelineConfig config);
  const PipelineConfig& config() const { return config_; }
  // True when frames of `size` get the pinhole stand-in, not the given camera.
  bool IsStandIn(cv::Size size) const { return !camera_ || camera_->image_size() != size; }

 private:
  std::optional<CameraModel> camera_;
  PipelineConfig config_;
  double stand_in_hfov_rad_;
  std::map<std::pair<int, int>, std::unique_ptr<Pipeline>> pipelines_;
};

}  // namespace sv::vision
