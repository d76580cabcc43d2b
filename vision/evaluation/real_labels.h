#pragma once
// The labels of real RoboCup frames recorded by other teams (../shared/data/real, README.md there):
// YOLO box files and the Hamburg Bit-Bots' segmentation masks, and the two datasets' layouts and
// class numbers. Scoring against them: real_scorer.h (docs/evaluation.md, "Real frames").
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/core/result.h"

namespace sv::vision {

// One labelled box, in pixels of its image.
struct LabelBox {
  int class_id = 0;
  cv::Rect2d rect_px;
  bool operator==(const LabelBox&) const = default;
};

// A YOLO label file: one box per line, "class cx cy w h" with the centre and the size normalised
// to the image (0..1; a box may reach a little past the border). Blank lines are skipped. Errors
// name the file and the line: a missing file, a line that is not five numbers, a negative or
// non-integer class, a non-finite value or a negative size.
Result<std::vector<LabelBox>> ReadYoloLabels(const std::filesystem::path& file, cv::Size image_size);

// Pixel values of a Bit-Bots segmentation mask (yoeo_segmentations/*.png).
inline constexpr uchar kSegmentationBackground = 0;
inline constexpr uchar kSegmentationLines = 1;
inline constexpr uchar kSegmentationField = 2;

// A segmentation mask as CV_8U of class values 0, 1, 2. The PNG may be grey or colour with equal
// channels. Errors name the file: missing or undecodable, a size other than `image_size`, channels
// that differ, or a value other than 0, 1, 2 (with its pixel).
Result<cv::Mat> ReadSegmentationMask(const std::filesystem::path& file, cv::Size image_size);

enum class RealDataset {
  kBitBots,  // bitbots-yoeo/data/custom: images/, labels/*.txt, yoeo_segmentations/*.png
  kMsl,      // robocup-ml-msl: *.jpg anywhere below the folder, each with its .txt beside it
};
// "bitbots", "msl".
const char* ToString(RealDataset dataset);
Result<RealDataset> ParseRealDataset(const std::string& name);

// The dataset's class numbers for what the pipeline detects (-1: the dataset has no such class).
struct RealClassMap {
  int ball = -1;
  int goal_post = -1;
  int robot = -1;
};
// Bit-Bots: 0 ball, 1 goalpost, 2 robot. MSL (obj.names): 0 ball, 1 obstacle (the robots), 4 goal
// post (2 human and 3 parking are not scored).
RealClassMap ClassMapOf(RealDataset dataset);

// One labelled frame's files.
struct RealFrameFiles {
  std::filesystem::path image;
  std::filesystem::path labels;        // YOLO boxes
  std::filesystem::path segmentation;  // Bit-Bots only; empty for MSL
};

// The dataset's frames, in natural name order of their paths. Errors name the folder: missing,
// not laid out as the dataset is (Bit-Bots: no images/ folder), no images, or an image whose label
// file (or, for Bit-Bots, segmentation mask) is missing.
Result<std::vector<RealFrameFiles>> ListRealFrames(const std::filesystem::path& folder, RealDataset dataset);

}  // namespace sv::vision
