#pragma once
// Scoring the pipeline on real labelled frames (real_labels.h), in image space: the frames have no
// camera pose, so the pipeline runs its image-space rules (pipeline.h) and only what it reports in
// pixels is scored. The rules (docs/evaluation.md, "Real frames"):
//   field boundary  IoU of the filled polygon with the segmentation's field (values 1 and 2) where a
//                   mask exists: found at IoU >= boundary_min_iou, false below boundary_false_iou;
//                   every dataset: the on-field objects' (balls', robots') box bottom centres inside
//                   the polygon (within on_field_tolerance_px)
//   goal posts      a labelled box is found when a post's base lies in it, widened by the box's
//                   width across and 15 % of its height (at least 6 px each way): boxes are drawn
//                   tight around thin posts; a post in no widened box is false
//   robots          the obstacle's foot point, in the box widened by a tenth (at least 6 px)
//   balls           the ball's centre in the box; scored for the accepted balls and for all the
//                   ball stage's candidates (is the ball among them)
//   field lines     against the segmentation's line pixels (line_mask_score.h)
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vision/camera/camera_model.h"
#include "vision/core/result.h"
#include "vision/evaluation/line_mask_score.h"
#include "vision/evaluation/real_labels.h"
#include "vision/percepts/detections.h"
#include "vision/pipeline/pipeline_config.h"
#include "vision/pipeline/recording_runner.h"

namespace sv::vision {

struct RealScoreOptions {
  double boundary_min_iou = 0.85;   // a boundary is found at this IoU with the field mask or more; [0, 1]
  double boundary_false_iou = 0.1;  // ...and false below this one; [0, boundary_min_iou]
  double on_field_tolerance_px =
      10.0;  // an object's foot this far outside the polygon still counts as inside, px; [0, 100]
  LineMaskOptions lines;
  bool Check(std::string* why = nullptr) const;
};

// Labelled boxes of one class against detection points. Sums over frames.
struct BoxScore {
  int64_t labelled = 0;          // boxes of the class
  int64_t found = 0;             // of them, with a detection inside
  int64_t detections = 0;        // detections scored
  int64_t false_detections = 0;  // of them, in no box of the class
  // false_detections / detections; 0 without detections.
  double FalseShare() const {
    return detections > 0 ? static_cast<double>(false_detections) / static_cast<double>(detections) : 0.0;
  }
  // found / labelled; 0 without labels.
  double FoundShare() const { return labelled > 0 ? static_cast<double>(found) / static_cast<double>(labelled) : 0.0; }
  BoxScore& operator+=(const BoxScore& o);
  bool operator==(const BoxScore&) const = default;
};

struct FieldBoundaryScore {
  int64_t frames = 0;            // frames scored
  int64_t reported = 0;          // of them, with a boundary reported
  int64_t with_mask = 0;         // frames with a segmentation mask (the "labelled" boundaries)
  int64_t found = 0;             // of those, IoU >= boundary_min_iou
  int64_t false_detections = 0;  // reported boundaries with IoU < boundary_false_iou (frames with a mask)
  double iou_sum = 0.0;          // over the frames with a mask (0 where none was reported)
  int64_t objects = 0;           // on-field objects labelled (balls, robots)
  int64_t objects_inside = 0;    // of them, with the box's bottom centre inside the polygon
  double MeanIou() const { return with_mask > 0 ? iou_sum / static_cast<double>(with_mask) : 0.0; }
  FieldBoundaryScore& operator+=(const FieldBoundaryScore& o);
};

struct RealScore {
  int64_t frames = 0;
  FieldBoundaryScore field_boundary;
  BoxScore goal_posts, robots, balls, ball_candidates;
  int64_t line_frames = 0;  // frames with a line mask: `lines` covers those only
  LineMaskScore lines;
  RealScore& operator+=(const RealScore& o);
};

// A labelled box of class `class_id` is found when a point lies in it widened by `pad_px(box)` on
// each side (x, y); a point in no widened box of the class is false. Boxes of other classes are
// ignored.
BoxScore ScorePointsInBoxes(const std::vector<cv::Point2d>& points, const std::vector<LabelBox>& boxes, int class_id,
                            cv::Point2d (*pad_px)(const cv::Rect2d& box));

// One frame. `segmentation`: the frame's mask (ReadSegmentationMask) or empty. Contract: options
// checked; a non-empty segmentation is CV_8UC1 of `image_size`.
RealScore ScoreRealFrame(const Detections& detections, cv::Size image_size, const std::vector<LabelBox>& boxes,
                         const cv::Mat& segmentation, const RealClassMap& classes, const RealScoreOptions& options);

struct RealFrameScore {
  std::string image;  // the image's path
  RealScore score;
};

struct RealDatasetScore {
  RealDataset dataset = RealDataset::kBitBots;
  RealScore total;
  std::vector<RealFrameScore> frames;  // in ListRealFrames order
};

// Runs the pipeline over every labelled frame of the dataset folder (no pose: image-space rules)
// and scores it. `camera` is used for images of its size; others get a pinhole stand-in of
// `stand_in_hfov_rad`. Errors: a bad config or options, the folder (ListRealFrames), an image that
// cannot be read, a bad label or mask file (each named), or a cancelled run.
Result<RealDatasetScore> ScoreRealDataset(const std::filesystem::path& folder, RealDataset dataset,
                                          const PipelineConfig& config, const std::optional<CameraModel>& camera,
                                          double stand_in_hfov_rad, const RealScoreOptions& options = {},
                                          const RunProgress& progress = {});

}  // namespace sv::vision
