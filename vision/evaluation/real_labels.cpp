#include "vision/evaluation/real_labels.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "vision/io/file_sources.h"

namespace sv::vision {

namespace fs = std::filesystem;

Result<std::vector<LabelBox>> ReadYoloLabels(const fs::path& file, cv::Size image_size) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    return CodedError(ErrorCode::kNoSuchFile, file.string() + ": no such label file", {file.string()});
  std::ifstream in(file);
  if (!in) return Error{file.string() + ": cannot read"};
  std::vector<LabelBox> boxes;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    std::istringstream s(line);
    double c = 0, cx = 0, cy = 0, w = 0, h = 0;
    std::string rest;
    if (!(s >> c >> cx >> cy >> w >> h) || (s >> rest))
      return Error{where + "expected \"class cx cy w h\" (five numbers)"};
    if (!std::isfinite(c) || c < 0 || c != std::floor(c) || c > 1000)
      return Error{where + "class: expected a whole number >= 0"};
    if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(w) || !std::isfinite(h))
      return Error{where + "expected finite numbers"};
    if (w < 0 || h < 0) return Error{where + "w, h: a box's size cannot be negative"};
    boxes.push_back({static_cast<int>(c), cv::Rect2d((cx - w / 2) * image_size.width, (cy - h / 2) * image_size.height,
                                                     w * image_size.width, h * image_size.height)});
  }
  return boxes;
}

Result<cv::Mat> ReadSegmentationMask(const fs::path& file, cv::Size image_size) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    return CodedError(ErrorCode::kNoSuchFile, file.string() + ": no such mask file", {file.string()});
  const cv::Mat raw = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty() || raw.depth() != CV_8U) return Error{file.string() + ": cannot decode as an 8-bit image"};
  if (raw.size() != image_size)
    return Error{file.string() + ": " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) +
                 " does not match its image (" + std::to_string(image_size.width) + "x" +
                 std::to_string(image_size.height) + ")"};
  cv::Mat mask;
  if (raw.channels() == 1) {
    mask = raw;
  } else {
    std::vector<cv::Mat> planes;
    cv::split(raw, planes);
    mask = planes[0];
    for (int c = 1; c < std::min(3, raw.channels()); ++c)
      if (cv::countNonZero(planes[static_cast<size_t>(c)] != mask) > 0)
        return Error{file.string() + ": its colour channels differ (expected class values 0, 1, 2 in every channel)"};
  }
  cv::Mat bad = mask > kSegmentationField;
  if (cv::countNonZero(bad) > 0) {
    std::vector<cv::Point> where;
    cv::findNonZero(bad, where);
    const cv::Point p = where.front();
    return Error{file.string() + ": value " + std::to_string(mask.at<uchar>(p)) + " at (" + std::to_string(p.x) + ", " +
                 std::to_string(p.y) + "): expected 0 background, 1 lines, 2 field"};
  }
  return mask.clone();
}

const char* ToString(RealDataset dataset) {
  switch (dataset) {
    case RealDataset::kBitBots:
      return "bitbots";
    case RealDataset::kMsl:
      return "msl";
  }
  return "?";
}

Result<RealDataset> ParseRealDataset(const std::string& name) {
  if (name == "bitbots") return RealDataset::kBitBots;
  if (name == "msl") return RealDataset::kMsl;
  return Error{"unknown dataset \"" + name + "\" (expected bitbots or msl)"};
}

RealClassMap ClassMapOf(RealDataset dataset) {
  switch (dataset) {
    case RealDataset::kBitBots:
      return {0, 1, 2};
    case RealDataset::kMsl:
      return {0, 4, 1};
  }
  return {};
}

Result<std::vector<RealFrameFiles>> ListRealFrames(const fs::path& folder, RealDataset dataset) {
  const std::string name = folder.string();
  std::error_code ec;
  if (!fs::exists(folder, ec)) return CodedError(ErrorCode::kNoSuchFolder, name + ": no such folder", {name});
  if (!fs::is_directory(folder, ec)) return CodedError(ErrorCode::kNotAFolder, name + ": not a folder", {name});
  std::vector<RealFrameFiles> frames;
  if (dataset == RealDataset::kBitBots) {
    if (!fs::is_directory(folder / "images", ec))
      return Error{name +
                   ": not a Bit-Bots dataset folder (no images/; expected images/, labels/, yoeo_segmentations/)"};
    for (const auto& e : fs::directory_iterator(folder / "images", ec)) {
      if (!e.is_regular_file() || !IsImageFile(e.path())) continue;
      RealFrameFiles f;
      f.image = e.path();
      f.labels = folder / "labels" / (e.path().stem().string() + ".txt");
      f.segmentation = folder / "yoeo_segmentations" / (e.path().stem().string() + ".png");
      frames.push_back(f);
    }
  } else {
    for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (!it->is_regular_file() || !IsImageFile(it->path())) continue;
      RealFrameFiles f;
      f.image = it->path();
      f.labels = fs::path(it->path()).replace_extension(".txt");
      frames.push_back(f);
    }
  }
  if (ec) return Error{name + ": cannot list: " + ec.message()};
  if (frames.empty())
    return CodedError(ErrorCode::kNoImages, name + ": no images (png, jpg, bmp, ppm, tif) in this folder", {name});
  std::sort(frames.begin(), frames.end(), [](const RealFrameFiles& a, const RealFrameFiles& b) {
    return NaturalLess(a.image.string(), b.image.string());
  });
  for (const RealFrameFiles& f : frames) {
    if (!fs::is_regular_file(f.labels, ec)) return Error{f.image.string() + ": no label file " + f.labels.string()};
    if (!f.segmentation.empty() && !fs::is_regular_file(f.segmentation, ec))
      return Error{f.image.string() + ": no segmentation mask " + f.segmentation.string()};
  }
  return frames;
}

}  // namespace sv::vision
