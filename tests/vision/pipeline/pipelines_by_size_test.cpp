// PipelinesBySize: the given camera for frames of its size, a pinhole stand-in of the given field
// of view for every other size, one pipeline per size, kept.
#include "vision/pipeline/pipelines_by_size.h"

#include <cmath>

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

constexpr double kHfov = 70.0 * M_PI / 180.0;

TEST(PipelinesBySizeTest, TheCameraForItsOwnSizeAndAPinholeStandInForOthers) {
  const CameraModel camera = DefaultWideAngleCamera();
  PipelinesBySize pipelines(camera, PipelineConfig{}, kHfov);
  const cv::Size own = camera.image_size(), other(608, 800);
  EXPECT_FALSE(pipelines.IsStandIn(own));
  EXPECT_TRUE(pipelines.IsStandIn(other));
  EXPECT_EQ(pipelines.For(own).camera().model().fx(), camera.fx());
  const CameraModel& stand_in = pipelines.For(other).camera().model();
  EXPECT_EQ(stand_in.image_size(), other);
  // A pinhole of 70 deg across 608 px: fx = 304 / tan(35 deg).
  EXPECT_NEAR(stand_in.fx(), 304.0 / std::tan(kHfov / 2), 1e-6);
  // Built once per size and kept.
  EXPECT_EQ(&pipelines.For(other), &pipelines.For(other));
  EXPECT_NE(&pipelines.For(own), &pipelines.For(other));
}

TEST(PipelinesBySizeTest, WithoutACameraEverySizeGetsTheStandIn) {
  PipelinesBySize pipelines(std::nullopt, PipelineConfig{}, kHfov);
  EXPECT_TRUE(pipelines.IsStandIn({640, 480}));
  EXPECT_EQ(pipelines.For({640, 480}).camera().model().image_size(), cv::Size(640, 480));
}

}  // namespace
}  // namespace sv::vision
