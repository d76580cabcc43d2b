#include "vision/io/file_sources.h"
#include "vision/io/image_file.h"

#include <algorithm>
#include <cctype>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

void ApplyPose(const FileSourceOptions& o, Frame& frame) {
  if (!o.poses) return;
  FramePose p = o.poses->PoseAt(frame.stamp_s, frame.index);
  frame.has_pose = true;
  frame.ego_from_camera = p.ego_from_camera;
  frame.kinematics = p.kinematics;
}

// Grey and BGRA images become BGR: the pipeline's one input format.
cv::Mat ToBgr(const cv::Mat& m) {
  if (m.channels() == 3) return m;
  cv::Mat out;
  cv::cvtColor(m, out, m.channels() == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
  return out;
}

}  // namespace

bool FileSourceOptions::Check(std::string* why) const {
  if (!(fps > 0.0 && fps <= 1000.0)) {
    if (why) *why = "fps: must be in (0, 1000]";
    return false;
  }
  return true;
}

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      // Compare by magnitude: strip leading zeros, then length, then digits.
      size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

bool IsImageFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  static const char* kExts[] = {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".tif", ".tiff"};
  return std::any_of(std::begin(kExts), std::end(kExts), [&](const char* e) { return ext == e; });
}

ImageFolderSource::ImageFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> files,
                                     FileSourceOptions options)
    : folder_(std::move(folder)), files_(std::move(files)), options_(std::move(options)) {}

Result<std::unique_ptr<ImageFolderSource>> ImageFolderSource::Open(const std::filesystem::path& folder,
                                                                   const FileSourceOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  std::error_code ec;
  const std::string name = folder.string();
  if (!std::filesystem::exists(folder, ec)) return CodedError(ErrorCode::kNoSuchFolder, name + ": no such folder", {name});
  if (!std::filesystem::is_directory(folder, ec)) return CodedError(ErrorCode::kNotAFolder, name + ": not a folder", {name});
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.is_regular_file() && IsImageFile(entry.path())) files.push_back(entry.path());
  if (ec) return Error{folder.string() + ": cannot list: " + ec.message()};
  if (files.empty())
    return CodedError(ErrorCode::kNoImages, name + ": no images (png, jpg, bmp, ppm, tif) in this folder", {name});
  std::sort(files.begin(), files.end(), [](const auto& x, const auto& y) {
    return NaturalLess(x.filename().string(), y.filename().string());
  });
  return std::unique_ptr<ImageFolderSource>(new ImageFolderSource(folder, std::move(files), options));
}

ReadResult ImageFolderSource::Read(Frame& frame) {
  if (next_ >= files_.size()) {
    if (!options_.loop) return {ReadStatus::kEnd, "", {}};
    next_ = 0;
  }
  const std::filesystem::path& file = files_[next_];
  const int64_t index = static_cast<int64_t>(next_);
  ++next_;
  auto image = ReadImageFile(file, cv::IMREAD_COLOR);
  if (!image) return {ReadStatus::kBadFrame, image.error(), {}};
  frame.bgr = ToBgr(image.value());
  frame.index = index;
  frame.stamp_s = static_cast<double>(count_++) / options_.fps;
  frame.name = file.filename().string();
  ApplyPose(options_, frame);
  return {ReadStatus::kFrame, "", {}};
}

bool ImageFolderSource::Seek(int64_t index) {
  if (index < 0 || index >= static_cast<int64_t>(files_.size())) return false;
  next_ = static_cast<size_t>(index);
  count_ = index;  // stamps follow the position: frame i at i / fps
  return true;
}

std::string ImageFolderSource::Describe() const {
  return "folder " + folder_.string() + " (" + std::to_string(files_.size()) + " images)";
}

VideoFileSource::VideoFileSource(std::filesystem::path file, FileSourceOptions options)
    : file_(std::move(file)), options_(std::move(options)) {}

Result<std::unique_ptr<VideoFileSource>> VideoFileSource::Open(const std::filesystem::path& file,
                                                               const FileSourceOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    return CodedError(ErrorCode::kNoSuchFile, file.string() + ": no such video file", {file.string()});
  std::unique_ptr<VideoFileSource> s(new VideoFileSource(file, options));
  // Only the file backends: with CAP_ANY, OpenCV also offers the name to its camera backends
  // (gphoto2 and libdc1394 then scan the USB bus, slowly, and leak what they found).
  bool opened = false;
  for (const int backend : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
    try {
      opened = s->capture_.open(file.string(), backend) && s->capture_.isOpened();
    } catch (const cv::Exception&) {
      opened = false;
    }
    if (opened) break;
  }
  if (!opened)
    return CodedError(ErrorCode::kCannotOpenVideo, file.string() + ": cannot open as a video (unknown format or codec)", {file.string()});
  // A container can open while no frame decodes (a truncated file, or another file type that a
  // demuxer accepts): such a file is refused here, not taken for an empty video.
  if (!s->capture_.read(s->first_) || s->first_.empty())
    return CodedError(ErrorCode::kVideoHasNoFrames, file.string() + ": no frame of this video decodes (truncated, or not a video)",
                      {file.string()});
  const double count = s->capture_.get(cv::CAP_PROP_FRAME_COUNT);
  if (count >= 1 && count < 1e9) s->frame_count_ = static_cast<int64_t>(count);
  return s;
}

std::optional<int64_t> VideoFileSource::FrameCount() const {
  if (frame_count_ <= 0) return std::nullopt;
  return frame_count_;
}

bool VideoFileSource::Seek(int64_t index) {
  if (frame_count_ <= 0 || index < 0 || index >= frame_count_) return false;
  if (!capture_.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index))) return false;
  first_.release();
  index_ = index;
  return true;
}

ReadResult VideoFileSource::Read(Frame& frame) {
  cv::Mat image;
  if (!first_.empty()) {
    image = first_;
    first_.release();
  } else if (!capture_.read(image) || image.empty()) {
    if (options_.loop && index_ > 0) {
      capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
      if (capture_.read(image) && !image.empty()) index_ = 0;
    }
    // A video that ends at least two frames and a tenth before the count its container gives
    // was cut short (an interrupted copy or recording); that is said once, then the end. (A
    // container's estimate of its count can be a frame off.)
    if (image.empty() && !cut_short_said_ && frame_count_ - index_ >= 2 && index_ * 10 < frame_count_ * 9) {
      cut_short_said_ = true;
      return {ReadStatus::kBadFrame,
              file_.string() + ": ends after " + std::to_string(index_) + " of the " + std::to_string(frame_count_) +
                  " frames its container gives (cut short?)",
              {}};
    }
    if (image.empty()) return {ReadStatus::kEnd, "", {}};
  }
  const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
  frame.bgr = ToBgr(image);
  frame.index = index_;
  frame.stamp_s = ms > 0.0 ? ms / 1000.0 : static_cast<double>(index_) / options_.fps;
  frame.name = file_.filename().string() + "#" + std::to_string(index_);
  ++index_;
  ApplyPose(options_, frame);
  return {ReadStatus::kFrame, "", {}};
}

std::string VideoFileSource::Describe() const { return "video " + file_.string(); }

}  // namespace sv::vision
