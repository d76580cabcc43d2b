#include "tests/support/evaluation_fixture.h"

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"
#include "vision/io/recording.h"

namespace sv::test {

using Eigen::Vector2d;

vision::FieldPose ScenePose() { return {0.5, 0.0, 0.0}; }

std::vector<vision::FieldSegment> SceneMarks() {
  std::vector<vision::FieldSegment> marks = vision::FieldMarks(vision::FieldDimensions{});
  for (auto& m : marks) {
    m.a -= Vector2d(0.5, 0);
    m.b -= Vector2d(0.5, 0);
  }
  return marks;
}

vision::FrameTruth SceneTruth(int64_t index, const std::string& lighting) {
  vision::FrameTruth t;
  t.index = index;
  t.lighting = lighting;
  t.field_boundary.area_fraction = (480.0 - kFieldTopRow) / 480.0;
  t.field_boundary.mask_file = "labels/field/" + vision::FrameStem(index) + ".png";
  t.field_boundary.observable = true;

  vision::TruthBall b0;
  b0.center_px = {320, 360};
  b0.radius_px = 12;
  b0.ego_m = {1.2, 0.1};
  b0.visible_fraction = 1;
  b0.in_field = true;
  b0.distance_m = 1.2;
  b0.observable = true;
  vision::TruthBall b1 = b0;
  b1.center_px = {100, 300};
  b1.radius_px = 8;
  b1.in_field = false;
  b1.observable = false;
  t.balls = {b0, b1};

  auto piece = [](const char* name, const Vector2d& a, const Vector2d& b, bool observable) {
    vision::TruthLine l;
    l.name = name;
    l.a_m = a;
    l.b_m = b;
    l.length_m = (b - a).norm();
    l.observable = observable;
    return l;
  };
  t.lines = {piece("goal area opponent front", {3, -1.5}, {3, 1.5}, true),
             piece("touch line left", {0.5, 3}, {2.5, 3}, true), piece("touch line right", {1, -3}, {1.6, -3}, false)};
  for (const auto& s : vision::FieldLines(vision::FieldDimensions{}))
    t.field_lines.push_back({s.name, s.a - Vector2d(0.5, 0), s.b - Vector2d(0.5, 0)});

  vision::TruthCircle c;
  c.center_m = {-0.5, 0};
  c.radius_m = 0.75;
  c.visible_fraction = 0.5;
  c.observable = true;
  t.centre_circle = c;

  for (const auto& [p, observable] : std::vector<std::pair<Vector2d, bool>>{
           {{4, 1.3}, true}, {{4, -1.3}, true}, {{-5, 1.3}, false}, {{-5, -1.3}, false}}) {
    vision::TruthGoalPost g;
    g.base_m = p;
    g.distance_m = p.norm();
    g.base_visible = observable;
    g.margin_ok = observable;
    g.observable = observable;
    t.goal_posts.push_back(g);
  }
  for (const auto& [p, observable] : std::vector<std::pair<Vector2d, bool>>{{{2, 0.8}, true}, {{1.5, -1.2}, false}}) {
    vision::TruthRobot r;
    r.ego_m = p;
    r.feet_px = {{300, 250}, {320, 250}};
    r.feet_visible = observable;
    r.distance_m = p.norm();
    r.observable = observable;
    t.robots.push_back(r);
  }
  return t;
}

cv::Mat SceneFieldMask() {
  cv::Mat m = cv::Mat::zeros(480, 640, CV_8UC1);
  m.rowRange(kFieldTopRow, 480).setTo(255);
  return m;
}

std::vector<Vector2d> BoundaryFromRow(double top_row) { return {{0, top_row}, {639, top_row}, {639, 479}, {0, 479}}; }

vision::Detections EmptyDetections(int64_t index) {
  vision::Detections d;
  d.frame_index = index;
  d.frame_name = "frames/" + vision::FrameStem(index) + ".png";
  return d;
}

vision::Detections PerfectDetections(const vision::FrameTruth& t) {
  vision::Detections d = EmptyDetections(t.index);
  if (t.field_boundary.observable) {
    d.field_boundary.found = true;
    d.field_boundary.polygon_px = BoundaryFromRow(kFieldTopRow);
    d.field_boundary.probability = 1;
  }
  for (const auto& b : t.balls)
    if (b.observable) d.balls.push_back({b.center_px, b.radius_px, b.ego_m, 0.9});
  for (const auto& l : t.lines)
    if (l.observable) {
      vision::LineDetection ld;
      ld.a_m = l.a_m;
      ld.b_m = l.b_m;
      ld.probability = 0.8;
      d.lines.push_back(ld);
    }
  if (t.centre_circle && t.centre_circle->observable) {
    vision::CircleDetection c;
    c.center_m = t.centre_circle->center_m;
    c.points = 10;
    c.probability = 0.7;
    d.centre_circle = c;
  }
  for (const auto& g : t.goal_posts)
    if (g.observable) d.goal_posts.push_back({g.base_px, g.top_px, g.base_m, 0.6});
  for (const auto& r : t.robots)
    if (r.observable) {
      vision::ObstacleDetection o;
      o.ego_m = r.ego_m;
      o.probability = 0.5;
      d.obstacles.push_back(o);
    }
  return d;
}

std::vector<HandMadeFrame> SceneFrames(int n, const std::vector<std::string>& lightings) {
  std::vector<HandMadeFrame> frames;
  for (int i = 0; i < n; ++i)
    frames.push_back(
        {SceneTruth(i, lightings[static_cast<size_t>(i) % lightings.size()]), SceneFieldMask(), ScenePose(), ""});
  return frames;
}

std::filesystem::path WriteHandMadeRecording(const std::filesystem::path& folder,
                                             const std::vector<HandMadeFrame>& frames,
                                             const std::vector<std::string>& header_lightings) {
  std::filesystem::create_directories(folder / "frames");
  std::filesystem::create_directories(folder / "labels" / "field");
  vision::Json header = vision::Json::MakeObject();
  header.Set("format", vision::kRecordingFormat);
  header.Set("version", vision::kRecordingVersion);
  header.Set("frames", frames.size());
  header.Set("source", "synth");
  header.Set("seed", 7);
  header.Set("lightings", vision::Json::ArrayOf(header_lightings));
  WriteText(folder / "recording.json", header.Dump(2) + "\n");
  EXPECT_TRUE(vision::WriteCameraFile(folder / "camera.yaml", vision::DefaultWideAngleCamera()).ok());
  std::string metadata, truth;
  const cv::Mat black = cv::Mat::zeros(48, 64, CV_8UC3);  // the scorer never reads the frames
  for (const HandMadeFrame& f : frames) {
    vision::RecordedFrame meta;
    meta.index = f.truth.index;
    meta.file = "frames/" + vision::FrameStem(f.truth.index) + ".png";
    meta.stamp_s = static_cast<double>(f.truth.index) / 30.0;
    meta.lighting = f.metadata_lighting.empty() ? f.truth.lighting : f.metadata_lighting;
    meta.robot_pose = f.pose;
    metadata += vision::ToJson(meta).Dump() + "\n";
    truth += vision::ToJson(f.truth).Dump() + "\n";
    cv::imwrite((folder / meta.file).string(), black);
    if (!f.field_mask.empty()) cv::imwrite((folder / f.truth.field_boundary.mask_file).string(), f.field_mask);
  }
  WriteText(folder / "metadata.jsonl", metadata);
  WriteText(folder / "ground_truth.jsonl", truth);
  return folder;
}

void WriteDetectionsFile(const std::filesystem::path& file, const std::vector<vision::Detections>& detections) {
  std::string text;
  for (const auto& d : detections) text += vision::ToJson(d).Dump() + "\n";
  WriteText(file, text);
}

}  // namespace sv::test
