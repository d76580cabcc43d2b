#include "vision/pipeline/pipelines_by_size.h"

namespace sv::vision {

PipelinesBySize::PipelinesBySize(std::optional<CameraModel> camera, PipelineConfig config, double stand_in_hfov_rad)
    : camera_(std::move(camera)), config_(std::move(config)), stand_in_hfov_rad_(stand_in_hfov_rad) {}

const Pipeline& PipelinesBySize::For(cv::Size size) {
  auto& p = pipelines_[{size.width, size.height}];
  if (!p) p = std::make_unique<Pipeline>(Camera(IsStandIn(size) ? PinholeCamera(size, stand_in_hfov_rad_) : *camera_), config_);
  return *p;
}

void PipelinesBySize::SetConfig(PipelineConfig config) {
  config_ = std::move(config);
  for (auto& [size, pipeline] : pipelines_)
    if (pipeline) pipeline = std::make_unique<Pipeline>(pipeline->camera(), config_);
}

}  // namespace sv::vision
