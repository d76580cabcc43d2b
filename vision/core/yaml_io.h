#pragma once
// Reading and writing OpenCV FileStorage YAML with errors a user can act on.
//
// YamlReader wraps one mapping node. Every getter records its key as known; Finish() then reports
// the first problem met, or an unknown key (config is layered: a file sets only the keys it names,
// and a key we do not know is an error, not silently ignored). Messages read
// "<file>: <key path>: <problem>".
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/persistence.hpp>

#include "vision/core/result.h"

namespace sv::vision {

// What in `text` would make OpenCV 4.6's YAML parser loop for ever, or "" when there is none.
// OpenCV's document loop expects "---" wherever its first document ends before the text does, and
// spins without advancing on any other line that starts with '-'. The first document ends early
// only at a line indented less than its first key (" a: 1\n-b\n-c"; also "---%YAML:1.0\n-z", whose
// first key sits after the marker) or at a "..." end marker with text after it ("a: 1\n...\n-x\n-y").
// The parsers refuse all three before OpenCV sees the text; the project's files have none of them.
std::string YamlParserTrap(const std::string& text);

// An open YAML document. Plain YAML without the "%YAML:1.0" directive (ROS camera_info, hand-written
// configs) is accepted too.
class YamlDocument {
 public:
  static Result<YamlDocument> Open(const std::filesystem::path& path);
  static Result<YamlDocument> Parse(const std::string& text, const std::string& name);

  cv::FileNode root() const { return storage_->root(); }
  const std::string& name() const { return name_; }

 private:
  YamlDocument() = default;
  std::shared_ptr<cv::FileStorage> storage_;
  std::string name_;
};

class YamlReader {
 public:
  // `context` prefixes every message: "<file>" for a document root, "<file>: <key>" below it.
  YamlReader(cv::FileNode node, std::string context);

  bool Has(const std::string& key) const;
  // Optional getters leave `value` untouched when the key is absent; range checks are inclusive.
  void Get(const std::string& key, double& value, double min = -1e300, double max = 1e300);
  void Get(const std::string& key, int& value, int min = -2147483647, int max = 2147483647);
  void Get(const std::string& key, bool& value);
  void Get(const std::string& key, std::string& value);
  // A numeric sequence; `sizes` lists the accepted lengths (empty: any).
  void Get(const std::string& key, std::vector<double>& value, std::vector<size_t> sizes = {});
  // An !!opencv-matrix (or a ROS {rows, cols, data} mapping, or a flat sequence of rows*cols).
  void GetMatrix(const std::string& key, Eigen::MatrixXd& value, int rows, int cols);
  // As the getters above, but a missing key is an error.
  template <typename T, typename... Args>
  void Require(const std::string& key, T& value, Args&&... args) {
    if (!Has(key)) {
      Fail(key, "missing (required)");
      known_.insert(key);
      return;
    }
    Get(key, value, std::forward<Args>(args)...);
  }
  void RequireMatrix(const std::string& key, Eigen::MatrixXd& value, int rows, int cols);

  // A nested mapping; its keys are checked when the child's Finish() is called.
  std::optional<YamlReader> Child(const std::string& key);
  // Marks keys as known without reading them (keys kept for other tools, e.g. ROS's camera_name).
  void Ignore(const std::vector<std::string>& keys);

  // Records a problem found by the caller (a cross-field check).
  void Fail(const std::string& key, const std::string& problem);
  // Records the first error of a child reader's Finish() (or any other status) as this reader's.
  void Absorb(const Status& status);
  // The first problem met (by this reader or children that reported into it), else unknown keys.
  Status Finish();

 private:
  cv::FileNode Node(const std::string& key);
  std::string Where(const std::string& key) const;

  cv::FileNode node_;
  std::string context_;
  std::set<std::string> known_;
  std::optional<Error> first_error_;
};

// Formats a number so that reading it back gives the same double (17 significant digits).
std::string FormatDouble(double v);

}  // namespace sv::vision
