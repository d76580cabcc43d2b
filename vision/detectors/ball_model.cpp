#include "vision/detectors/ball_model.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <opencv2/core.hpp>

#include "vision/core/atomic_file.h"
#include "vision/core/check_fail.h"
#include "vision/core/resources.h"
#include "vision/core/whole_number.h"
#include "vision/core/yaml_io.h"

namespace sv::vision {
namespace {

bool Finite(float x) { return std::isfinite(x); }

// Reads a mapping's number; records the first problem in *why.
struct NodeReader {
  std::string why;
  double Number(const cv::FileNode& parent, const char* key, const std::string& where) {
    const cv::FileNode n = parent[key];
    if (n.empty() || (!n.isReal() && !n.isInt())) {
      if (why.empty()) why = where + key + ": missing or not a number";
      return 0;
    }
    return static_cast<double>(n);
  }
  int Int(const cv::FileNode& parent, const char* key, const std::string& where) {
    const double v = Number(parent, key, where);
    if (!IsWholeNumberIn(v, -kMaxInt, kMaxInt)) {
      if (why.empty()) why = where + key + ": expected an integer";
      return 0;
    }
    return static_cast<int>(v);
  }
  std::vector<float> Floats(const cv::FileNode& parent, const char* key, const std::string& where) {
    std::vector<float> out;
    const cv::FileNode n = parent[key];
    if (!n.isSeq()) {
      if (why.empty()) why = where + key + ": missing or not a list of numbers";
      return out;
    }
    for (const cv::FileNode& x : n) {
      if (!x.isReal() && !x.isInt()) {
        if (why.empty()) why = where + key + ": not a list of numbers";
        return {};
      }
      out.push_back(static_cast<float>(static_cast<double>(x)));
    }
    return out;
  }
};

// `root` is a mapping (YamlDocument refuses any other top level).
Result<BallModel> FromRoot(const cv::FileNode& root, const std::string& name) {
  const cv::FileNode format = root["format"];
  if (!format.isString() || static_cast<std::string>(format) != kBallModelFormat)
    return Error{name + ": not a ball model (format must be \"" + std::string(kBallModelFormat) + "\")"};
  NodeReader r;
  const int version = r.Int(root, "version", "");
  if (!r.why.empty()) return Error{name + ": " + r.why};
  if (version != kBallModelVersion)
    return Error{name + ": ball model version " + std::to_string(version) + " is not supported (this build reads version " +
                 std::to_string(kBallModelVersion) + ")"};
  BallModel m;
  const cv::FileNode hog = root["hog"];
  if (!hog.isMap()) return Error{name + ": hog: missing (the HOG layout)"};
  m.layout.window_px = r.Int(hog, "window_px", "hog.");
  m.layout.cell_px = r.Int(hog, "cell_px", "hog.");
  m.layout.block_px = r.Int(hog, "block_px", "hog.");
  m.layout.block_stride_px = r.Int(hog, "block_stride_px", "hog.");
  m.layout.bins = r.Int(hog, "bins", "hog.");
  m.layout.context = r.Number(hog, "context", "hog.");
  m.layout.signed_gradient = r.Int(hog, "signed_gradient", "hog.") != 0;
  m.layout.energy_cell_px = r.Int(hog, "energy_cell_px", "hog.");
  const cv::FileNode colour = root["colour"];
  if (!colour.isMap()) return Error{name + ": colour: missing (the ball's histograms)"};
  m.colour.bins.h = r.Int(colour, "h_bins", "colour.");
  m.colour.bins.s = r.Int(colour, "s_bins", "colour.");
  m.colour.bins.v = r.Int(colour, "v_bins", "colour.");
  m.colour.bins.grey_s = r.Int(colour, "grey_s", "colour.");
  m.colour.disc_fraction = r.Number(colour, "disc_fraction", "colour.");
  m.colour.max_distance = r.Number(colour, "max_distance", "colour.");
  const cv::FileNode prototypes = colour["prototypes"];
  if (!prototypes.isSeq()) return Error{name + ": colour.prototypes: missing or not a list"};
  int p = 0;
  for (const cv::FileNode& h : prototypes) {
    const std::string where = "colour.prototypes[" + std::to_string(p++) + "].";
    if (!h.isMap()) return Error{name + ": " + where + ": expected a mapping {h, s, v}"};
    m.colour.prototypes.push_back({r.Floats(h, "h", where), r.Floats(h, "s", where), r.Floats(h, "v", where)});
  }
  const cv::FileNode stages = root["stages"];
  if (!stages.isSeq()) return Error{name + ": stages: missing or not a list"};
  int k = 0;
  for (const cv::FileNode& s : stages) {
    const std::string where = "stages[" + std::to_string(k++) + "].";
    if (!s.isMap()) return Error{name + ": " + where + ": expected a mapping"};
    CascadeStage stage;
    stage.threshold = static_cast<float>(r.Number(s, "threshold", where));
    stage.positive_median = static_cast<float>(r.Number(s, "positive_median", where));
    const std::vector<float> flat = r.Floats(s, "stumps", where);
    if (!r.why.empty()) break;
    if (flat.empty() || flat.size() % 4 != 0)
      return Error{name + ": " + where + "stumps: expected 4 numbers per stump (feature, threshold, left, right)"};
    for (size_t i = 0; i < flat.size(); i += 4) {
      if (!IsWholeNumberIn(flat[i], 0, kMaxInt)) return Error{name + ": " + where + "stumps: a feature index is not a non-negative integer"};
      stage.stumps.push_back({static_cast<int>(flat[i]), flat[i + 1], flat[i + 2], flat[i + 3]});
    }
    m.cascade.stages.push_back(std::move(stage));
  }
  if (const cv::FileNode d = root["description"]; d.isString()) m.description = static_cast<std::string>(d);
  if (!r.why.empty()) return Error{name + ": " + r.why};
  std::string why;
  if (!m.Check(&why)) return Error{name + ": " + why};
  return m;
}

void WriteFloats(cv::FileStorage& fs, const char* key, const std::vector<float>& v) {
  fs << key << "[:";
  for (float x : v) fs << x;
  fs << "]";
}

}  // namespace

bool BallModel::Check(std::string* why) const {
  std::string w;
  if (!layout.Check(&w)) return CheckFail(why, "hog." + w);
  const int features = layout.FeatureCount();
  for (size_t k = 0; k < cascade.stages.size(); ++k) {
    const CascadeStage& s = cascade.stages[k];
    const std::string where = "stages[" + std::to_string(k) + "].";
    if (s.stumps.empty()) return CheckFail(why, where + "stumps: a stage needs at least one stump");
    if (!Finite(s.threshold) || !Finite(s.positive_median)) return CheckFail(why, where + "threshold: not finite");
    for (const Stump& t : s.stumps) {
      if (t.feature < 0 || t.feature >= features)
        return CheckFail(why, where + "stumps: feature " + std::to_string(t.feature) + " outside the " +
                                  std::to_string(features) + " HOG features");
      if (!Finite(t.threshold) || !Finite(t.left) || !Finite(t.right)) return CheckFail(why, where + "stumps: a value is not finite");
    }
  }
  if (!colour.bins.Check(&w)) return CheckFail(why, "colour." + w);
  if (!(colour.disc_fraction > 0 && colour.disc_fraction <= 1)) return CheckFail(why, "colour.disc_fraction: must be in (0, 1]");
  if (!(colour.max_distance >= 0 && colour.max_distance <= 1)) return CheckFail(why, "colour.max_distance: must be in [0, 1]");
  for (size_t k = 0; k < colour.prototypes.size(); ++k) {
    const HsvHistograms& p = colour.prototypes[k];
    const std::string where = "colour.prototypes[" + std::to_string(k) + "]";
    if (p.h.size() != static_cast<size_t>(colour.bins.hue_length()) || p.s.size() != static_cast<size_t>(colour.bins.s) ||
        p.v.size() != static_cast<size_t>(colour.bins.v))
      return CheckFail(why, where + ": the histograms' lengths differ from h_bins (+1 with grey_s), s_bins, v_bins");
    for (const auto* h : {&p.h, &p.s, &p.v})
      for (float x : *h)
        if (!Finite(x) || x < 0) return CheckFail(why, where + ": a histogram value is negative or not finite");
  }
  return true;
}

Result<BallModel> ParseBallModel(const std::string& text, const std::string& name) {
  auto doc = YamlDocument::Parse(text, name);  // empty text, OpenCV's hangs and its exceptions
  if (!doc) return Error{doc.error()};
  try {
    return FromRoot(doc->root(), name);
  } catch (const std::exception& e) {  // OpenCV may throw while reading a node
    std::string what = e.what();
    what.resize(std::min(what.find('\n'), what.size()));
    return Error{name + ": not a ball model (" + what + ")"};
  }
}

Result<BallModel> ReadBallModel(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return Error{text.error()};
  return ParseBallModel(text.value(), path.string());
}

std::string FormatBallModel(const BallModel& m) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "format" << kBallModelFormat << "version" << kBallModelVersion;
  fs << "description" << m.description;
  fs << "hog"
     << "{"
     << "window_px" << m.layout.window_px << "cell_px" << m.layout.cell_px << "block_px" << m.layout.block_px
     << "block_stride_px" << m.layout.block_stride_px << "bins" << m.layout.bins << "signed_gradient"
     << (m.layout.signed_gradient ? 1 : 0) << "energy_cell_px" << m.layout.energy_cell_px << "context"
     << m.layout.context << "}";
  fs << "colour" << "{" << "h_bins" << m.colour.bins.h << "s_bins" << m.colour.bins.s << "v_bins" << m.colour.bins.v << "grey_s" << m.colour.bins.grey_s
     << "disc_fraction" << m.colour.disc_fraction << "max_distance" << m.colour.max_distance;
  fs << "prototypes" << "[";
  for (const HsvHistograms& p : m.colour.prototypes) {
    fs << "{";
    WriteFloats(fs, "h", p.h);
    WriteFloats(fs, "s", p.s);
    WriteFloats(fs, "v", p.v);
    fs << "}";
  }
  fs << "]" << "}";
  fs << "stages" << "[";
  for (const CascadeStage& s : m.cascade.stages) {
    fs << "{" << "threshold" << s.threshold << "positive_median" << s.positive_median << "stumps" << "[:";
    for (const Stump& t : s.stumps) fs << t.feature << t.threshold << t.left << t.right;
    fs << "]" << "}";
  }
  fs << "]";
  return fs.releaseAndGetString();
}

Status WriteBallModel(const std::filesystem::path& path, const BallModel& model) {
  std::string why;
  SV_REQUIRE(model.Check(&why), "WriteBallModel: " + why);
  return WriteFileAtomically(path, FormatBallModel(model));
}

std::filesystem::path DefaultBallModelPath() { return ResourcesDir() / "models" / "ball_cascade.yaml"; }

Result<std::shared_ptr<const BallModel>> DefaultBallModel() {
  static std::mutex mutex;
  static std::shared_ptr<const BallModel> model;
  static std::string error;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!model && error.empty()) {
    auto m = ReadBallModel(DefaultBallModelPath());
    if (m) model = std::make_shared<const BallModel>(std::move(m).value());
    else error = m.error();
  }
  if (model) return model;
  return Error{error};
}

}  // namespace sv::vision
