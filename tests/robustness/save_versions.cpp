#include "tests/robustness/save_versions.h"

#include <unistd.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>

#include "calibration/ball/sample_set.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/core/atomic_file.h"
#include "vision/geometry/robot_config.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::robustness {
namespace {

namespace fs = std::filesystem;
using calibration::SampleEntry;
using calibration::SampleLabel;
using calibration::SampleSet;
using vision::Error;

vision::CameraModel CameraVersion(int version, vision::CalibrationRecord* record) {
  vision::CameraParameters p = vision::DefaultWideAngleCamera().parameters();
  p.fx += 7.5 * version;
  p.cy -= 3.25 * version;
  record->calibration_time = version ? "2026-12-21 01:00:01" : "2026-12-20 23:59:59";
  record->nr_of_frames = 300;
  // A few kilobytes, so that a save takes more than one write.
  for (int i = 0; i < 300; ++i) record->per_view_reprojection_errors.push_back(0.2 + 1e-3 * i + 0.1 * version);
  return vision::CameraModel(p);
}

vision::PipelineConfig PipelineVersion(int version) {
  vision::PipelineConfig c;
  if (version) {
    c.green.h_min = 33;
    c.white.v_min = 140;
    c.relative_white.factor = 1.45;
  }
  return c;
}

vision::RobotConfig RobotVersion(int version) {
  vision::RobotConfig c;
  if (version) {
    c.description.name = "robot after calibration";
    c.offset.translation_m = Eigen::Vector3d(0.01, -0.02, 0.003);
    c.offset.rotation_rad = Eigen::Vector3d(0.02, 0.05, -0.01);
  }
  return c;
}

std::string ExpectedText(SavedKind kind, int version) {
  switch (kind) {
    case SavedKind::kCameraFile: {
      vision::CalibrationRecord record;
      const vision::CameraModel camera = CameraVersion(version, &record);
      return vision::FormatOpenCvCameraFile(camera, record);
    }
    case SavedKind::kPipelineConfig:
      return vision::FormatPipelineConfig(PipelineVersion(version));
    case SavedKind::kRobotConfig:
      return vision::FormatRobotConfig(RobotVersion(version));
    case SavedKind::kSampleSet:
      break;
  }
  SV_REQUIRE(false, "ExpectedText: not a file kind");
  return {};
}

// The loop's negatives: a uniform grey crop whose level is stored as the origin's frame.
constexpr const char* kLoopSource = "save-loop";
constexpr const char* kBaseSource = "base";

cv::Mat GreyCrop(int level) { return cv::Mat(24, 24, CV_8UC3, cv::Scalar::all(level)); }

cv::Mat PositiveFrame() {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(40, 140, 40));
  cv::circle(frame, {160, 120}, 20, cv::Scalar(240, 240, 240), cv::FILLED);
  cv::circle(frame, {160, 120}, 8, cv::Scalar(20, 20, 20), cv::FILLED);
  return frame;
}

}  // namespace

const char* KindName(SavedKind kind) {
  switch (kind) {
    case SavedKind::kCameraFile:
      return "camera";
    case SavedKind::kPipelineConfig:
      return "pipeline_config";
    case SavedKind::kRobotConfig:
      return "robot_config";
    case SavedKind::kSampleSet:
      return "sample_set";
  }
  return "?";
}

vision::Status RunSaveLoop(SavedKind kind, const fs::path& path, int ready_fd) {
  std::optional<SampleSet> set;
  if (kind == SavedKind::kSampleSet) {
    auto opened = SampleSet::Open(path);
    if (!opened) return opened.failure();
    set = std::move(opened).value();
  }
  const char ready = 'r';
  if (::write(ready_fd, &ready, 1) != 1) return Error{"cannot say ready"};
  ::close(ready_fd);
  for (long step = 0;; ++step) {
    const vision::Status s =
        set ? RunSampleSetStep(*set, step) : SaveFileVersion(kind, path, static_cast<int>(step % 2));
    if (!s) return s;
  }
}

vision::Status SaveFileVersion(SavedKind kind, const fs::path& path, int version) {
  switch (kind) {
    case SavedKind::kCameraFile: {
      vision::CalibrationRecord record;
      const vision::CameraModel camera = CameraVersion(version, &record);
      return vision::WriteCameraFile(path, camera, record);
    }
    case SavedKind::kPipelineConfig:
      return vision::WritePipelineConfig(path, PipelineVersion(version));
    case SavedKind::kRobotConfig:
      return vision::WriteRobotConfig(path, RobotVersion(version));
    case SavedKind::kSampleSet:
      break;
  }
  SV_REQUIRE(false, "SaveFileVersion: not a file kind");
  return vision::Ok();
}

vision::Result<int> CheckFileVersion(SavedKind kind, const fs::path& path) {
  vision::Status loaded = vision::Ok();
  switch (kind) {
    case SavedKind::kCameraFile:
      if (auto r = vision::ReadCameraFile(path); !r) loaded = r.failure();
      break;
    case SavedKind::kPipelineConfig:
      if (auto r = vision::ReadPipelineConfig(path); !r) loaded = r.failure();
      break;
    case SavedKind::kRobotConfig:
      if (auto r = vision::ReadRobotConfig(path); !r) loaded = r.failure();
      break;
    case SavedKind::kSampleSet:
      SV_REQUIRE(false, "CheckFileVersion: not a file kind");
  }
  if (!loaded) return Error{"the loader refuses it: " + loaded.error()};
  auto text = vision::ReadWholeFile(path);
  if (!text) return text.failure();
  for (int version : {0, 1})
    if (text.value() == ExpectedText(kind, version)) return version;
  return Error{path.string() + ": loads, but is neither version (" + std::to_string(text->size()) + " bytes)"};
}

vision::Status CreateBaseSampleSet(const fs::path& folder) {
  auto set = SampleSet::Create(folder);
  if (!set) return set.failure();
  std::vector<calibration::NewSample> base;
  for (int level : {60, 90})
    base.push_back({SampleLabel::kNegative, GreyCrop(level), {0, 0, 16, 16}, {kBaseSource, level}});
  auto added = set.value().AddMany(base);
  if (!added) return added.failure();
  return vision::Ok();
}

vision::Status RunSampleSetStep(SampleSet& set, long step) {
  std::vector<int> loop_ids;
  for (const SampleEntry& e : set.entries())
    if (e.origin.source == kLoopSource && !e.augmented) loop_ids.push_back(e.id);
  if (!loop_ids.empty()) {
    auto removed = set.Delete(loop_ids);
    if (!removed) return removed.failure();
    return vision::Ok();
  }
  if ((step / 2) % 2 == 0) {
    std::vector<calibration::NewSample> batch;
    for (int k = 0; k < 3; ++k) {
      const int level = static_cast<int>((step * 7 + k * 50) % 200) + 20;
      batch.push_back({SampleLabel::kNegative, GreyCrop(level), {k * 20, 0, 16, 16}, {kLoopSource, level}});
    }
    auto added = set.AddMany(batch);
    if (!added) return added.failure();
  } else {
    auto added = set.AddPositive(PositiveFrame(), {140, 100, 40, 40}, {kLoopSource, -1});
    if (!added) return added.failure();
  }
  return vision::Ok();
}

vision::Result<int> CheckSampleSet(const fs::path& folder) {
  auto set = SampleSet::Open(folder);
  if (!set) return Error{"SampleSet::Open refuses it: " + set.error()};
  int base = 0, negatives = 0, originals = 0, augmented = 0;
  std::set<int> original_ids;
  for (const SampleEntry& e : set->entries()) {
    auto crop = set->LoadCrop(e);
    if (!crop) return crop.failure();
    if (crop->channels() != 3 || crop->empty()) return Error{set->CropPath(e).string() + ": not a BGR crop"};
    if (e.label == SampleLabel::kNegative) {
      const cv::Mat diff = crop.value() != cv::Scalar::all(static_cast<double>(e.origin.frame));
      if (crop->size() != cv::Size(24, 24) || cv::countNonZero(diff.reshape(1)) != 0)
        return Error{set->CropPath(e).string() + ": not the crop saved for sample " + std::to_string(e.id)};
      (e.origin.source == kBaseSource ? base : negatives) += 1;
    } else if (e.augmented) {
      ++augmented;
    } else {
      ++originals;
      original_ids.insert(e.id);
    }
  }
  for (const SampleEntry& e : set->entries())
    if (e.augmented && !original_ids.count(e.parent))
      return Error{"augmented sample " + std::to_string(e.id) + " without its original"};
  const std::string counts = std::to_string(base) + " base, " + std::to_string(negatives) + " loop negatives, " +
                             std::to_string(originals) + " positives, " + std::to_string(augmented) + " augmented";
  if (base != 2) return Error{"the base samples are not all there: " + counts};
  if (negatives == 0 && originals == 0 && augmented == 0) return 0;
  if (negatives == 3 && originals == 0 && augmented == 0) return 3;
  if (negatives == 0 && originals == 1 && augmented == 9) return 10;
  return Error{"neither the old set nor the new one: " + counts};
}

int CountTemporaryFiles(const fs::path& folder) {
  int n = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp") != std::string::npos) ++n;
  }
  return n;
}

}  // namespace sv::robustness
