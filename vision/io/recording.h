#pragma once
// The recording folder: the format the renderer writes, the GUI records live camera data in, and
// every command reads (docs/formats.md, "Recording folder"):
//
//   DIR/recording.json     header: format, version, frame count, source, seed
//   DIR/camera.yaml        the camera that took the frames (OpenCV FileStorage YAML)
//   DIR/robot.yaml         the robot description and offset in use (robot_config.h)
//   DIR/frames/000000.png  the frames
//   DIR/metadata.jsonl     one JSON object per frame: file, stamp, poses (see RecordedFrame)
//   DIR/ground_truth.jsonl (rendered recordings only) one JSON object per frame: see ground_truth.h
//   DIR/labels/field/000000.png (rendered only) the true field region, 255 inside
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vision/camera/camera_model.h"
#include "vision/core/json.h"
#include "vision/geometry/field_model.h"
#include "vision/geometry/robot_config.h"
#include "vision/io/frame_source.h"

namespace sv::vision {

inline constexpr const char* kRecordingFormat = "soccer-vision-recording";
inline constexpr int kRecordingVersion = 1;

struct RecordingHeader {
  int frames = 0;
  std::string source;               // "synth", "camera /dev/video0", ...
  std::optional<uint64_t> seed;     // rendered recordings
  std::vector<std::string> lightings;  // conditions present (rendered recordings)
  std::optional<std::string> variety;  // rendered: "some" or "wide" (absent: none, as in older recordings)
  std::optional<std::string> lens;     // rendered with variety: the variety lens chosen (absent: the given camera)
};

// One line of metadata.jsonl.
struct RecordedFrame {
  int64_t index = 0;
  std::string file;                 // relative to the recording folder, e.g. "frames/000000.png"
  double stamp_s = 0.0;
  std::string lighting;             // "normal", "poor", "natural", "dark"; empty for live data
  std::optional<FieldPose> robot_pose;      // where the robot stood, when known
  std::optional<KinematicState> kinematics; // IMU and head joints
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d ego_from_camera = Eigen::Isometry3d::Identity();
  bool motion_blur = false;
};

Json ToJson(const RecordedFrame& f);
Result<RecordedFrame> RecordedFrameFromJson(const Json& j);
Json MatrixToJson(const Eigen::Isometry3d& t);  // row-major 16 numbers
Result<Eigen::Isometry3d> IsometryFromJson(const Json* j, const std::string& where);

struct Recording {
  std::filesystem::path folder;
  RecordingHeader header;
  CameraModel camera;
  RobotConfig robot;
  std::vector<RecordedFrame> frames;
  bool has_ground_truth = false;
  std::filesystem::path FramePath(size_t i) const { return folder / frames[i].file; }
};

// Reads the header, camera, robot and metadata (not the images). Errors name the file and line.
Result<Recording> ReadRecording(const std::filesystem::path& folder);

// Writes a recording frame by frame. Each frame's image is written atomically and its metadata
// line appended and flushed at once, so an interrupted recording keeps every frame written so far.
class RecordingWriter {
 public:
  static Result<std::unique_ptr<RecordingWriter>> Create(const std::filesystem::path& folder, const CameraModel& camera,
                                                         const RobotConfig& robot, RecordingHeader header);
  ~RecordingWriter();
  // Writes frame.bgr as frames/NNNNNN.png and the metadata line; fills meta.index and meta.file.
  Status Append(const cv::Mat& bgr, RecordedFrame meta, int png_compression = 1);
  // Rewrites recording.json with the final frame count.
  Status Finish();
  const std::filesystem::path& folder() const { return folder_; }
  int64_t frames_written() const { return count_; }

 private:
  RecordingWriter(std::filesystem::path folder, RecordingHeader header);
  Status WriteHeader();
  std::filesystem::path folder_;
  RecordingHeader header_;
  int64_t count_ = 0;
  std::FILE* metadata_ = nullptr;
};

// Plays a recording back as a FrameSource; each frame carries the recorded pose.
class RecordingSource final : public FrameSource {
 public:
  static Result<std::unique_ptr<RecordingSource>> Open(const std::filesystem::path& folder, bool loop = false);
  ReadResult Read(Frame& frame) override;
  std::string Describe() const override;
  std::optional<int64_t> FrameCount() const override { return static_cast<int64_t>(recording_.frames.size()); }
  // The next Read returns frame `index` (of recording().frames); false, and no change, past the end.
  bool Seek(int64_t index) override;
  const Recording& recording() const { return recording_; }

 private:
  explicit RecordingSource(Recording recording, bool loop) : recording_(std::move(recording)), loop_(loop) {}
  Recording recording_;
  bool loop_;
  size_t next_ = 0;
};

bool IsRecordingFolder(const std::filesystem::path& folder);
// "000042" for frame 42: the stem of frame and label files.
std::string FrameStem(int64_t index);

}  // namespace sv::vision
