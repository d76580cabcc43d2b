#pragma once
// Frame sources over files: a folder of images and a video file.
#include <filesystem>
#include <memory>
#include <vector>

#include <opencv2/videoio.hpp>

#include "vision/core/result.h"
#include "vision/io/frame_source.h"
#include "vision/io/pose_source.h"

namespace sv::vision {

struct FileSourceOptions {
  double fps = 30.0;  // stamps frame i at i / fps when the file has no time of its own; (0, 1000]
  bool loop = false;  // start again at the end instead of reporting kEnd
  std::shared_ptr<const PoseSource> poses;  // null: identity pose
  bool Check(std::string* why = nullptr) const;
};

// Images (png, jpg, jpeg, bmp, ppm, pgm, tif, tiff) of a folder in natural name order
// ("frame2" before "frame10").
class ImageFolderSource final : public FrameSource {
 public:
  static Result<std::unique_ptr<ImageFolderSource>> Open(const std::filesystem::path& folder,
                                                         const FileSourceOptions& options = {});
  ReadResult Read(Frame& frame) override;
  std::string Describe() const override;
  std::optional<int64_t> FrameCount() const override { return static_cast<int64_t>(files_.size()); }
  bool Seek(int64_t index) override;
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  ImageFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> files, FileSourceOptions options);
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;
  FileSourceOptions options_;
  size_t next_ = 0;
  int64_t count_ = 0;
};

class VideoFileSource final : public FrameSource {
 public:
  static Result<std::unique_ptr<VideoFileSource>> Open(const std::filesystem::path& file,
                                                       const FileSourceOptions& options = {});
  ReadResult Read(Frame& frame) override;
  std::string Describe() const override;
  // Known when the container states its frame count (most files do; some streams do not).
  std::optional<int64_t> FrameCount() const override;
  bool Seek(int64_t index) override;

 private:
  VideoFileSource(std::filesystem::path file, FileSourceOptions options);
  std::filesystem::path file_;
  FileSourceOptions options_;
  cv::VideoCapture capture_;
  cv::Mat first_;  // the first frame, decoded by Open to prove the file is a video; Read returns it first
  int64_t index_ = 0;
  int64_t frame_count_ = 0;  // from the container; 0: unknown
  bool cut_short_said_ = false;  // a video ending well before frame_count_ is said once (kBadFrame)
};

// Natural order: digit runs compare as numbers.
bool NaturalLess(const std::string& a, const std::string& b);
bool IsImageFile(const std::filesystem::path& path);

}  // namespace sv::vision
