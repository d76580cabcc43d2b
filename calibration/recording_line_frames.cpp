#include "calibration/recording_line_frames.h"

#include <opencv2/imgcodecs.hpp>

#include "vision/camera/camera.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/pipeline/pipeline.h"
#include "vision/io/image_file.h"

namespace sv::calibration {

vision::Result<RecordingLineFrames> LineFramesFromRecording(const vision::Recording& rec,
                                                            const vision::RobotDescription& robot,
                                                            const vision::PipelineConfig& config, int64_t first,
                                                            int64_t count, const JobCallbacks& callbacks) {
  RecordingLineFrames out;
  const vision::Camera camera(rec.camera);
  const int64_t last = count > INT64_MAX - first ? INT64_MAX : first + count;
  const size_t total = rec.frames.size();
  for (size_t i = 0; i < total; ++i) {
    const vision::RecordedFrame& rf = rec.frames[i];
    if (rf.index < first || rf.index >= last) continue;
    if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
    callbacks.Report(static_cast<double>(i) / static_cast<double>(total), "detecting lines");
    if (!rf.robot_pose || !rf.kinematics) {
      ++out.without_pose;
      continue;
    }
    const std::filesystem::path path = rec.folder / rf.file;
    vision::Frame frame;
    auto image = vision::ReadImageFile(path, cv::IMREAD_COLOR);
    if (!image) {
      out.problems.push_back(image.error() + "; skipped");
      continue;
    }
    frame.bgr = std::move(image).value();
    if (frame.bgr.size() != rec.camera.image_size()) {
      out.problems.push_back(path.string() + ": not the camera's image size; skipped");
      continue;
    }
    frame.index = rf.index;
    frame.has_pose = true;
    frame.ego_from_camera = rf.ego_from_camera;
    const vision::Projection projection(camera, frame.ego_from_camera);
    vision::FrameContext ctx(frame, projection);
    vision::PrepareColours(ctx, config);
    vision::PrepareField(ctx, config);
    const vision::FieldLineResult lines = vision::DetectFieldLines(ctx, config.field_lines);
    LineFrame lf;
    lf.name = rf.file;
    lf.ego_from_torso = rf.ego_from_torso;
    lf.torso_from_camera = vision::TorsoFromCamera(robot, rf.kinematics->head_yaw_rad, rf.kinematics->head_pitch_rad);
    lf.robot_pose = *rf.robot_pose;
    for (const vision::LineCandidate& c : lines.accepted) lf.segments.push_back({c.a_px, c.b_px});
    out.frames.push_back(std::move(lf));
  }
  if (out.frames.empty())
    return vision::Error{rec.folder.string() + ": no frame with a known field pose and kinematics in the range" +
                         (out.without_pose > 0 ? " (" + std::to_string(out.without_pose) + " without)" : std::string())};
  callbacks.Report(1.0, "detecting lines");
  return out;
}

}  // namespace sv::calibration
