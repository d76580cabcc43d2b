#include "vision/evaluation/real_scorer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"
#include "vision/evaluation/matching.h"
#include "vision/pipeline/pipelines_by_size.h"
#include "vision/io/image_file.h"

namespace sv::vision {

bool RealScoreOptions::Check(std::string* why) const {
  if (!std::isfinite(boundary_min_iou) || boundary_min_iou < 0 || boundary_min_iou > 1)
    return CheckFail(why, "boundary_min_iou: must be in [0, 1]");
  if (!std::isfinite(boundary_false_iou) || boundary_false_iou < 0 || boundary_false_iou > boundary_min_iou)
    return CheckFail(why, "boundary_false_iou: must be in [0, boundary_min_iou]");
  if (!std::isfinite(on_field_tolerance_px) || on_field_tolerance_px < 0 || on_field_tolerance_px > 100)
    return CheckFail(why, "on_field_tolerance_px: must be in [0, 100]");
  std::string lines_why;
  if (!lines.Check(&lines_why)) return CheckFail(why, "lines." + lines_why);
  return true;
}

BoxScore& BoxScore::operator+=(const BoxScore& o) {
  labelled += o.labelled;
  found += o.found;
  detections += o.detections;
  false_detections += o.false_detections;
  return *this;
}

FieldBoundaryScore& FieldBoundaryScore::operator+=(const FieldBoundaryScore& o) {
  frames += o.frames;
  reported += o.reported;
  with_mask += o.with_mask;
  found += o.found;
  false_detections += o.false_detections;
  iou_sum += o.iou_sum;
  objects += o.objects;
  objects_inside += o.objects_inside;
  return *this;
}

RealScore& RealScore::operator+=(const RealScore& o) {
  frames += o.frames;
  field_boundary += o.field_boundary;
  goal_posts += o.goal_posts;
  robots += o.robots;
  balls += o.balls;
  ball_candidates += o.ball_candidates;
  line_frames += o.line_frames;
  lines += o.lines;
  return *this;
}

BoxScore ScorePointsInBoxes(const std::vector<cv::Point2d>& points, const std::vector<LabelBox>& boxes, int class_id,
                            cv::Point2d (*pad_px)(const cv::Rect2d& box)) {
  BoxScore s;
  std::vector<cv::Rect2d> widened;
  for (const LabelBox& b : boxes) {
    if (b.class_id != class_id) continue;
    const cv::Rect2d& r = b.rect_px;
    const cv::Point2d m = pad_px ? pad_px(r) : cv::Point2d(0, 0);
    widened.emplace_back(r.x - m.x, r.y - m.y, r.width + 2 * m.x, r.height + 2 * m.y);
  }
  s.labelled = static_cast<int64_t>(widened.size());
  s.detections = static_cast<int64_t>(points.size());
  std::vector<bool> found(widened.size(), false);
  for (const cv::Point2d& p : points) {
    bool in_any = false;
    for (size_t i = 0; i < widened.size(); ++i) {
      // Closed on all sides (cv::Rect2d::contains is half-open).
      const cv::Rect2d& r = widened[i];
      if (p.x >= r.x && p.x <= r.x + r.width && p.y >= r.y && p.y <= r.y + r.height) {
        in_any = true;
        found[i] = true;
      }
    }
    if (!in_any) ++s.false_detections;
  }
  s.found = std::count(found.begin(), found.end(), true);
  return s;
}

namespace {

cv::Point2d PostPad(const cv::Rect2d& r) { return {std::max(6.0, r.width), std::max(6.0, 0.15 * r.height)}; }
cv::Point2d RobotPad(const cv::Rect2d& r) { return {std::max(6.0, 0.1 * r.width), std::max(6.0, 0.1 * r.height)}; }

cv::Point2d Pt(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

}  // namespace

RealScore ScoreRealFrame(const Detections& d, cv::Size image_size, const std::vector<LabelBox>& boxes,
                         const cv::Mat& segmentation, const RealClassMap& classes, const RealScoreOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), "ScoreRealFrame: " + why);
  SV_REQUIRE(segmentation.empty() || (segmentation.type() == CV_8UC1 && segmentation.size() == image_size),
             "ScoreRealFrame: the segmentation must be CV_8UC1 of the image's size");
  RealScore s;
  s.frames = 1;

  // Field boundary.
  FieldBoundaryScore& fb = s.field_boundary;
  fb.frames = 1;
  fb.reported = d.field_boundary.found;
  std::vector<cv::Point2f> polygon;
  if (d.field_boundary.found)
    for (const auto& p : d.field_boundary.polygon_px)
      polygon.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  if (!segmentation.empty()) {
    fb.with_mask = 1;
    // The rule of the rendered recordings' evaluator (matching.h): vertices kept to 1/256 px.
    const cv::Mat truth = segmentation > kSegmentationBackground;
    const double iou = d.field_boundary.found ? PolygonMaskIoU(d.field_boundary.polygon_px, truth) : 0.0;
    fb.iou_sum = d.field_boundary.found ? iou : 0.0;
    fb.found = d.field_boundary.found && iou >= options.boundary_min_iou;
    fb.false_detections = d.field_boundary.found && iou < options.boundary_false_iou;
  }
  for (const LabelBox& b : boxes) {
    if (b.class_id != classes.ball && b.class_id != classes.robot) continue;
    ++fb.objects;
    const cv::Point2f foot(static_cast<float>(b.rect_px.x + b.rect_px.width / 2),
                           static_cast<float>(std::min(b.rect_px.y + b.rect_px.height, image_size.height - 1.0)));
    if (polygon.size() >= 3)
      fb.objects_inside += cv::pointPolygonTest(polygon, foot, true) >= -options.on_field_tolerance_px;
  }

  // Points in boxes.
  std::vector<cv::Point2d> bases, feet, balls, candidates;
  for (const GoalPostDetection& p : d.goal_posts) bases.push_back(Pt(p.base_px));
  for (const ObstacleDetection& o : d.obstacles) feet.push_back(Pt(o.foot_px));
  for (const BallDetection& b : d.balls) balls.push_back(Pt(b.center_px));
  for (const BallCandidate& c : d.ball_candidates) candidates.push_back(Pt(c.center_px));
  s.goal_posts = ScorePointsInBoxes(bases, boxes, classes.goal_post, PostPad);
  s.robots = ScorePointsInBoxes(feet, boxes, classes.robot, RobotPad);
  s.balls = ScorePointsInBoxes(balls, boxes, classes.ball, nullptr);
  s.ball_candidates = ScorePointsInBoxes(candidates, boxes, classes.ball, nullptr);

  // Field lines.
  if (!segmentation.empty()) {
    s.line_frames = 1;
    s.lines = ScoreLinesAgainstMask(d.lines, segmentation == kSegmentationLines, options.lines);
  }
  return s;
}

Result<RealDatasetScore> ScoreRealDataset(const std::filesystem::path& folder, RealDataset dataset,
                                          const PipelineConfig& config, const std::optional<CameraModel>& camera,
                                          double stand_in_hfov_rad, const RealScoreOptions& options,
                                          const RunProgress& progress) {
  std::string why;
  if (!config.Check(&why)) return Error{"pipeline config: " + why};
  if (!options.Check(&why)) return Error{"real-frame scoring options: " + why};
  if (!std::isfinite(stand_in_hfov_rad) || stand_in_hfov_rad <= 0 || stand_in_hfov_rad >= M_PI)
    return Error{"stand-in field of view: must be in (0, 180) degrees"};
  auto files = ListRealFrames(folder, dataset);
  if (!files) return files.failure();
  PipelinesBySize pipelines(camera, config, stand_in_hfov_rad);
  const RealClassMap classes = ClassMapOf(dataset);
  RealDatasetScore out;
  out.dataset = dataset;
  int64_t done = 0;
  for (const RealFrameFiles& f : *files) {
    auto read = ReadImageFile(f.image, cv::IMREAD_COLOR);
    if (!read) return read.failure();
    const cv::Mat& bgr = read.value();
    auto boxes = ReadYoloLabels(f.labels, bgr.size());
    if (!boxes) return boxes.failure();
    cv::Mat segmentation;
    if (!f.segmentation.empty()) {
      auto m = ReadSegmentationMask(f.segmentation, bgr.size());
      if (!m) return m.failure();
      segmentation = std::move(m).value();
    }
    Frame frame;
    frame.bgr = bgr;
    frame.index = done;
    frame.name = f.image.filename().string();
    frame.has_pose = false;
    const Detections d = pipelines.For(bgr.size()).Process(frame);
    RealFrameScore fs{f.image.string(), ScoreRealFrame(d, bgr.size(), *boxes, segmentation, classes, options)};
    out.total += fs.score;
    out.frames.push_back(std::move(fs));
    ++done;
    if (progress && !progress(done, static_cast<int64_t>(files->size()))) return Error{"cancelled"};
  }
  return out;
}

}  // namespace sv::vision
