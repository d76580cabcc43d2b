#include "vision/core/yaml_io.h"

#include <cmath>
#include <cstdio>
#include <string_view>
#include <regex>
#include <sstream>

#include <opencv2/core.hpp>

#include "vision/core/atomic_file.h"

namespace sv::vision {
namespace {

// OpenCV reports "... in function '(12): Incorrect indentation'"; keep "line 12: Incorrect indentation".
std::string DescribeParseError(const cv::Exception& e, int line_offset) {
  static const std::regex kLine(R"(\((\d+)\): ([^']*))");
  std::smatch m;
  const std::string text = e.what();
  if (std::regex_search(text, m, kLine)) {
    const int line = std::stoi(m[1].str()) - line_offset;
    return "not valid YAML: line " + std::to_string(line) + ": " + m[2].str();
  }
  return "not valid YAML: " + e.msg;
}

bool IsNumber(const cv::FileNode& n) { return n.isInt() || n.isReal(); }

// Whether an !!opencv-matrix's rows and cols agree with its data before OpenCV reads it: OpenCV
// allocates rows x cols first, so a short file could ask for gigabytes.
bool MatrixSizeMatchesData(const cv::FileNode& n) {
  if (!n.isMap()) return true;  // not a matrix mapping: OpenCV's own error
  const cv::FileNode r = n["rows"], c = n["cols"], d = n["data"];
  if (!r.isInt() || !c.isInt() || !d.isSeq()) return false;
  const int64_t rows = static_cast<int>(r), cols = static_cast<int>(c);
  return rows >= 0 && cols >= 0 && rows * cols == static_cast<int64_t>(d.size());
}

}  // namespace

std::string YamlParserTrap(const std::string& text) {
  size_t first_indent = std::string::npos;
  bool ended = false;  // after a "..." line
  int line_number = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line_number;
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    const size_t indent = line.find_first_not_of(" \t");
    if (indent == std::string_view::npos || line[indent] == '#' || line[indent] == '\r') continue;  // blank or comment
    const auto where = [&] { return "line " + std::to_string(line_number); };  // only for the message
    if (ended) return where() + " follows the document end marker ...";
    if (line.substr(0, 3) == "---" && line.find_first_not_of(" \t\r", 3) != std::string_view::npos)
      return where() + " has text after the document marker ---";
    if (line.substr(indent, 3) == "...") {
      const size_t rest = line.find_first_not_of(" \t\r", indent + 3);
      if (rest != std::string_view::npos && line[rest] != '#') return where() + " has text after the document end marker ...";
      ended = true;
      continue;
    }
    if (first_indent == std::string::npos) {
      if (line[0] == '%' || line.substr(0, 3) == "---") continue;  // directives
      first_indent = indent;
    } else if (indent < first_indent) {
      return where() + " is indented less than the first key";
    }
  }
  return {};
}

Result<YamlDocument> YamlDocument::Open(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return text.failure();
  return Parse(text.value(), path.string());
}

Result<YamlDocument> YamlDocument::Parse(const std::string& text, const std::string& name) {
  // OpenCV recognises YAML in memory only by its directive; plain YAML gets one prepended.
  const bool has_directive = text.rfind("%YAML", 0) == 0;
  const std::string source = has_directive ? text : "%YAML:1.0\n" + text;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    return CodedError(ErrorCode::kEmptyFile, name + ": empty file", {name});
  if (const std::string trap = YamlParserTrap(text); !trap.empty())
    return CodedError(ErrorCode::kNotParsable, name + ": " + trap, {name, trap});
  YamlDocument doc;
  doc.name_ = name;
  try {
    doc.storage_ = std::make_shared<cv::FileStorage>(
        source, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_AUTO);
    if (!doc.storage_->isOpened())
      return CodedError(ErrorCode::kNotParsable, name + ": not a YAML file OpenCV can read", {name, "not a YAML file OpenCV can read"});
    if (!doc.storage_->root().isMap())
      return CodedError(ErrorCode::kNotParsable, name + ": expected a mapping of keys at the top", {name, "expected a mapping of keys at the top"});
  } catch (const cv::Exception& e) {
    const std::string why = DescribeParseError(e, has_directive ? 0 : 1);
    return CodedError(ErrorCode::kNotParsable, name + ": " + why, {name, why});
  } catch (const std::exception& e) {  // OpenCV's parser lets some inputs end in std::length_error
    const std::string why = std::string("not valid YAML (") + e.what() + ")";
    return CodedError(ErrorCode::kNotParsable, name + ": " + why, {name, why});
  }
  return doc;
}

YamlReader::YamlReader(cv::FileNode node, std::string context)
    : node_(std::move(node)), context_(std::move(context)) {}

std::string YamlReader::Where(const std::string& key) const { return context_ + ": " + key; }

void YamlReader::Fail(const std::string& key, const std::string& problem) {
  if (!first_error_) first_error_ = CodedError(ErrorCode::kBadValue, Where(key) + ": " + problem, {Where(key), problem});
}

bool YamlReader::Has(const std::string& key) const {
  return !node_.empty() && node_.isMap() && !node_[key].empty() && !node_[key].isNone();
}

cv::FileNode YamlReader::Node(const std::string& key) {
  known_.insert(key);
  return node_[key];
}

void YamlReader::Get(const std::string& key, double& value, double min, double max) {
  if (!Has(key)) { known_.insert(key); return; }
  const cv::FileNode n = Node(key);
  if (!IsNumber(n)) return Fail(key, "expected a number");
  const double v = static_cast<double>(n);
  if (!(v >= min && v <= max))
    return Fail(key, "must be in [" + FormatDouble(min) + ", " + FormatDouble(max) + "], got " + FormatDouble(v));
  value = v;
}

void YamlReader::Get(const std::string& key, int& value, int min, int max) {
  if (!Has(key)) { known_.insert(key); return; }
  const cv::FileNode n = Node(key);
  if (!n.isInt()) return Fail(key, "expected an integer");
  const int v = static_cast<int>(n);
  if (v < min || v > max)
    return Fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(v));
  value = v;
}

void YamlReader::Get(const std::string& key, bool& value) {
  if (!Has(key)) { known_.insert(key); return; }
  const cv::FileNode n = Node(key);
  if (n.isInt()) {
    const int v = static_cast<int>(n);
    if (v != 0 && v != 1) return Fail(key, "expected true/false (or 1/0)");
    value = v == 1;
    return;
  }
  if (n.isString()) {
    std::string s = static_cast<std::string>(n);
    // OpenCV keeps an inline comment ("true   # ...") in plain scalars: drop it.
    if (const size_t hash = s.find(" #"); hash != std::string::npos) s.resize(hash);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
    if (s == "true" || s == "True") { value = true; return; }
    if (s == "false" || s == "False") { value = false; return; }
  }
  Fail(key, "expected true/false (or 1/0)");
}

void YamlReader::Get(const std::string& key, std::string& value) {
  if (!Has(key)) { known_.insert(key); return; }
  const cv::FileNode n = Node(key);
  if (!n.isString()) return Fail(key, "expected a string");
  value = static_cast<std::string>(n);
}

void YamlReader::Get(const std::string& key, std::vector<double>& value, std::vector<size_t> sizes) {
  if (!Has(key)) { known_.insert(key); return; }
  const cv::FileNode n = Node(key);
  std::vector<double> out;
  if (n.isSeq()) {
    for (const auto& item : n) {
      if (!IsNumber(item)) return Fail(key, "expected a sequence of numbers");
      out.push_back(static_cast<double>(item));
    }
  } else if (n.isMap() && n["dt"].empty() && n["data"].isSeq()) {  // ROS: {rows, cols, data}
    for (const auto& item : n["data"]) {
      if (!IsNumber(item)) return Fail(key, "data: expected numbers");
      out.push_back(static_cast<double>(item));
    }
  } else {
    cv::Mat m;
    if (!MatrixSizeMatchesData(n)) return Fail(key, "rows x cols differs from the number of data values");
    try {
      n >> m;
    } catch (const cv::Exception&) {
      return Fail(key, "expected a sequence of numbers");
    }
    if (m.empty() || (m.rows != 1 && m.cols != 1)) return Fail(key, "expected a sequence of numbers");
    m.convertTo(m, CV_64F);
    out.assign(m.begin<double>(), m.end<double>());
  }
  if (!sizes.empty() && std::find(sizes.begin(), sizes.end(), out.size()) == sizes.end()) {
    std::string list;
    for (size_t i = 0; i < sizes.size(); ++i) list += (i ? (i + 1 == sizes.size() ? " or " : ", ") : "") + std::to_string(sizes[i]);
    return Fail(key, "expected " + list + " numbers, got " + std::to_string(out.size()));
  }
  value = std::move(out);
}

void YamlReader::GetMatrix(const std::string& key, Eigen::MatrixXd& value, int rows, int cols) {
  if (!Has(key)) { known_.insert(key); return; }
  const cv::FileNode n = Node(key);
  const std::string want = "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
  std::vector<double> data;
  if (n.isMap() && !n["data"].empty() && n["dt"].empty()) {  // ROS: {rows, cols, data}
    const cv::FileNode r = n["rows"], c = n["cols"], d = n["data"];
    if (!r.isInt() || !c.isInt() || !d.isSeq()) return Fail(key, want + " as {rows, cols, data}");
    if (static_cast<int>(r) != rows || static_cast<int>(c) != cols)
      return Fail(key, want + ", got " + std::to_string(static_cast<int>(r)) + "x" + std::to_string(static_cast<int>(c)));
    for (const auto& item : d) {
      if (!IsNumber(item)) return Fail(key, "data: expected numbers");
      data.push_back(static_cast<double>(item));
    }
  } else if (n.isSeq()) {
    for (const auto& item : n) {
      if (!IsNumber(item)) return Fail(key, want + " (a sequence of numbers)");
      data.push_back(static_cast<double>(item));
    }
  } else {
    cv::Mat m;
    if (!MatrixSizeMatchesData(n)) return Fail(key, "rows x cols differs from the number of data values");
    try {
      n >> m;
    } catch (const cv::Exception&) {
      return Fail(key, want);
    }
    if (m.empty()) return Fail(key, want);
    if (m.rows != rows || m.cols != cols)
      return Fail(key, want + ", got " + std::to_string(m.rows) + "x" + std::to_string(m.cols));
    m.convertTo(m, CV_64F);
    data.assign(m.begin<double>(), m.end<double>());
  }
  if (static_cast<int>(data.size()) != rows * cols)
    return Fail(key, want + ", got " + std::to_string(data.size()) + " numbers");
  value.resize(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) value(i, j) = data[static_cast<size_t>(i * cols + j)];
  for (int i = 0; i < value.size(); ++i)
    if (!std::isfinite(value.data()[i])) return Fail(key, "contains a value that is not a finite number");
}

void YamlReader::RequireMatrix(const std::string& key, Eigen::MatrixXd& value, int rows, int cols) {
  if (!Has(key)) {
    known_.insert(key);
    return Fail(key, "missing (required)");
  }
  GetMatrix(key, value, rows, cols);
}

std::optional<YamlReader> YamlReader::Child(const std::string& key) {
  if (!Has(key)) { known_.insert(key); return std::nullopt; }
  const cv::FileNode n = Node(key);
  if (!n.isMap()) {
    Fail(key, "expected a mapping of keys");
    return std::nullopt;
  }
  return YamlReader(n, Where(key));
}

void YamlReader::Absorb(const Status& status) {
  if (!status.ok() && !first_error_) first_error_ = status.failure();
}

void YamlReader::Ignore(const std::vector<std::string>& keys) { known_.insert(keys.begin(), keys.end()); }

Status YamlReader::Finish() {
  if (first_error_) return *first_error_;
  if (node_.isMap()) {
    for (const std::string& key : node_.keys())
      if (!known_.count(key)) return CodedError(ErrorCode::kUnknownKey, Where(key) + ": unknown key", {Where(key)});
  }
  return Ok();
}

std::string FormatDouble(double v) {
  if (v == 0 && std::signbit(v)) return "-0.0";  // "-0" would read back as the integer 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace sv::vision
