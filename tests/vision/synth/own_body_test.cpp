#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/core.hpp>

#include "tests/support/synth_view.h"
#include "vision/detectors/body_mask.h"
#include <opencv2/imgcodecs.hpp>
#include "vision/synth/synth_sequence.h"

namespace sv {
namespace {

TEST(OwnBodyExplore, Numbers) {
  for (double pitch : {0.0, 0.1, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 1.0}) {
    for (double yaw : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
      const test::SynthView v =
          test::RenderView(vision::MakeFieldScene(vision::FieldDimensions{}), vision::FieldPose{0.5, 0.5, 0.3}, yaw, pitch);
      const cv::Mat mask = vision::BodyMask(v.projection(), vision::BodyMaskOptions{});
      int feet = 0, legs = 0, covered = 0, masked = cv::countNonZero(mask);
      for (int r = 0; r < 480; ++r)
        for (int c = 0; c < 640; ++c) {
          const uint16_t id = v.out.object_ids.at<uint16_t>(r, c);
          if (!vision::IsOwnBodyId(id)) continue;
          (id == vision::kIdOwnLegs ? legs : feet)++;
          covered += mask.at<uint8_t>(r, c) != 0;
        }
      std::printf("pitch %.2f yaw %+.1f feet %6d legs %6d covered %.4f mask %d\n", pitch, yaw, feet, legs,
                  feet + legs ? double(covered) / (feet + legs) : 1.0, masked);
    }
  }
}

TEST(OwnBodyExplore, Dump) {
  int k = 0;
  for (double pitch : {0.8, 1.0})
    for (double yaw : {0.0, 0.6, 1.2}) {
      vision::Illumination il = test::CleanLighting();
      il.directional_shadows = true;
      il.to_light = Eigen::Vector3f(-0.5f, 0.3f, 0.8f).normalized();
      const test::SynthView v =
          test::RenderView(vision::MakeFieldScene(vision::FieldDimensions{}), vision::FieldPose{0.0, 0.0, 0.0}, yaw, pitch, il);
      cv::Mat img = v.out.bgr.clone();
      const cv::Mat mask = vision::BodyMask(v.projection(), vision::BodyMaskOptions{});
      cv::imwrite("/tmp/explore/view" + std::to_string(k) + ".png", img);
      for (int r = 0; r < 480; ++r)
        for (int c = 0; c < 640; ++c)
          if (mask.at<uint8_t>(r, c)) img.at<cv::Vec3b>(r, c)[2] = 255;
      cv::imwrite("/tmp/explore/mask" + std::to_string(k++) + ".png", img);
    }
  vision::SynthSequenceOptions o;
  o.frames = 40;
  o.seed = 1;
  vision::SynthSequence seq(o);
  for (int i = 0; i < 40; i += 3) {
    const auto s = seq.Frame(i);
    const auto out = test::SharedRenderer().Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    std::printf("frame %d pitch %.2f yaw %.2f\n", i, s.kinematics.head_pitch_rad, s.kinematics.head_yaw_rad);
    cv::imwrite("/tmp/explore/seq" + std::to_string(i) + ".png", out.bgr);
  }
}

TEST(OwnBodyExplore, Others) {
  std::vector<vision::BodyMaskOptions> boxes(3);
  boxes[1].min_m = {-0.12, -0.13, 0.0}; boxes[1].max_m = {0.16, 0.13, 0.51};
  boxes[2].min_m = {-0.12, -0.13, 0.0}; boxes[2].max_m = {0.16, 0.13, 0.51}; boxes[2].dilate_px = 3;
  for (size_t bi = 0; bi < boxes.size(); ++bi) {
    // own coverage
    double worst = 1.0;
    for (double pitch : {0.7, 0.8, 0.9, 1.0})
      for (double yaw : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
        const test::SynthView v = test::RenderView(vision::MakeFieldScene(vision::FieldDimensions{}), vision::FieldPose{0, 0, 0}, yaw, pitch);
        const cv::Mat mask = vision::BodyMask(v.projection(), boxes[bi]);
        int n = 0, in = 0;
        for (int r = 0; r < 480; ++r)
          for (int c = 0; c < 640; ++c)
            if (vision::IsOwnBodyId(v.out.object_ids.at<uint16_t>(r, c))) { ++n; in += mask.at<uint8_t>(r, c) != 0; }
        if (n) worst = std::min(worst, double(in) / n);
      }
    std::printf("box %zu worst own coverage %.4f\n", bi, worst);
    for (double d : {0.5, 0.6, 0.7, 0.8}) {
      int worst_in = 0;
      for (double b : {0.0, 0.5, 1.0})
        for (double ryaw : {0.0, M_PI / 2, M_PI, 0.8})
          for (double pitch : {0.7, 0.85, 1.0}) {
            vision::Scene sc = vision::MakeFieldScene(vision::FieldDimensions{});
            vision::AddRobot(sc, {d * std::cos(b), d * std::sin(b), ryaw});
            const test::SynthView v = test::RenderView(sc, vision::FieldPose{0, 0, 0}, b, pitch);
            const cv::Mat mask = vision::BodyMask(v.projection(), boxes[bi]);
            int in = 0;
            for (int r = 0; r < 480; ++r)
              for (int c = 0; c < 640; ++c) {
                const uint16_t id = v.out.object_ids.at<uint16_t>(r, c);
                if (id != v.scene.robots[0].foot_ids[0] && id != v.scene.robots[0].foot_ids[1]) continue;
                in += mask.at<uint8_t>(r, c) != 0;
              }
            worst_in = std::max(worst_in, in);
          }
      std::printf("box %zu d %.2f worst foot px in mask %d\n", bi, d, worst_in);
    }
  }
}

}  // namespace
}  // namespace sv
