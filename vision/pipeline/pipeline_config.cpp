#include "vision/pipeline/pipeline_config.h"

#include <charconv>
#include <functional>
#include <sstream>

#include "vision/core/atomic_file.h"
#include "vision/core/check_fail.h"
#include "vision/core/yaml_io.h"
#include "vision/pipeline/pipeline_config_keys.h"

namespace sv::vision {
namespace {

class ReadVisitor {
 public:
  explicit ReadVisitor(YamlReader& root) : stack_{&root} {}
  void Range(const std::string& key, HsvRange& r, const char*) {
    auto child = top().Child(key);
    if (!child) return;
    child->Get("h_min", r.h_min, 0, 179);
    child->Get("h_max", r.h_max, 0, 179);
    child->Get("s_min", r.s_min, 0, 255);
    child->Get("s_max", r.s_max, 0, 255);
    child->Get("v_min", r.v_min, 0, 255);
    child->Get("v_max", r.v_max, 0, 255);
    std::string why;
    if (!r.Check(&why)) child->Fail(why.substr(0, why.find(':')), why.substr(why.find(':') + 2));
    top().Absorb(child->Finish());
  }
  void Section(const std::string& key, const char*, const std::function<void()>& body) {
    auto child = top().Child(key);
    if (!child) return;
    stack_.push_back(&*child);
    body();
    stack_.pop_back();
    top().Absorb(child->Finish());
  }
  void Int(const std::string& key, int& v, int lo, int hi, const char*) { top().Get(key, v, lo, hi); }
  void Bool(const std::string& key, bool& v, const char*) { top().Get(key, v); }
  void Real(const std::string& key, double& v, double lo, double hi, const char*) { top().Get(key, v, lo, hi); }
  void Vec3(const std::string& key, Eigen::Vector3d& v, const char*) {
    std::vector<double> d;
    if (!top().Has(key)) return top().Get(key, d);
    top().Get(key, d, {3});
    if (d.size() == 3) v = Eigen::Vector3d(d[0], d[1], d[2]);
  }

 private:
  YamlReader& top() { return *stack_.back(); }
  std::vector<YamlReader*> stack_;
};

class WriteVisitor {
 public:
  explicit WriteVisitor(std::ostringstream& s) : s_(s) {}
  void Range(const std::string& key, const HsvRange& r, const char* comment) {
    s_ << "# " << comment << "\n" << key << ":\n";
    s_ << "   h_min: " << r.h_min << "\n   h_max: " << r.h_max << "\n";
    s_ << "   s_min: " << r.s_min << "\n   s_max: " << r.s_max << "\n";
    s_ << "   v_min: " << r.v_min << "\n   v_max: " << r.v_max << "\n";
  }
  void Section(const std::string& key, const char* comment, const std::function<void()>& body) {
    s_ << "# " << comment << "\n" << key << ":\n";
    indent_ = "   ";
    body();
    indent_.clear();
  }
  void Bool(const std::string& key, bool v, const char* comment) {
    s_ << indent_ << key << ": " << (v ? 1 : 0) << "   # " << comment << " (1: on, 0: off)\n";
  }
  void Int(const std::string& key, int v, int lo, int hi, const char* comment) {
    s_ << indent_ << key << ": " << v << "   # " << comment << " [" << lo << ", " << hi << "]\n";
  }
  void Real(const std::string& key, double v, double lo, double hi, const char* comment) {
    s_ << indent_ << key << ": " << FormatReal(v) << "   # " << comment << " [" << FormatReal(lo) << ", " << FormatReal(hi) << "]\n";
  }
  void Vec3(const std::string& key, const Eigen::Vector3d& v, const char* comment) {
    s_ << indent_ << key << ": [" << FormatReal(v.x()) << ", " << FormatReal(v.y()) << ", " << FormatReal(v.z())
       << "]   # " << comment << "\n";
  }

 private:
  // Short but exact (the shortest form that reads back as the same double), and always a decimal
  // point so YAML reads a real.
  static std::string FormatReal(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string t(buf, r.ptr);
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";
    return t;
  }
  std::ostringstream& s_;
  std::string indent_;
};

}  // namespace

bool RelativeBlackOptions::Check(std::string* why) const {
  if (!(factor >= 0.05 && factor <= 1)) {
    if (why) *why = "factor: must be in [0.05, 1]";
    return false;
  }
  return true;
}

bool RelativeWhiteOptions::Check(std::string* why) const {
  if (!(factor >= 1 && factor <= 5)) return CheckFail(why, "factor: must be in [1, 5]");
  if (v_floor < 0 || v_floor > 255) return CheckFail(why, "v_floor: must be in [0, 255]");
  return true;
}

bool CentreCircleOptions::Check(std::string* why) const {
  if (!(max_segment_length_m > 0)) {
    if (why) *why = "max_segment_length_m: must be > 0";
    return false;
  }
  std::string w;
  if (!evidence.Check(&w)) {
    if (why) *why = "evidence_" + w;
    return false;
  }
  return fit.Check(why);
}

bool PipelineConfig::Check(std::string* why) const {
  std::string w;
  auto fail = [&](const std::string& section) {
    if (why) *why = section + "." + w;
    return false;
  };
  if (!green.Check(&w)) return fail("green");
  if (!white.Check(&w)) return fail("white");
  if (!black.Check(&w)) return fail("black");
  if (!ball_colour.Check(&w)) return fail("ball_colour");
  if (!relative_white.Check(&w)) return fail("relative_white");
  if (!relative_black.Check(&w)) return fail("relative_black");
  if (!field_boundary.Check(&w)) return fail("field_boundary");
  if (!ball.Check(&w)) return fail("ball");
  if (!field_lines.Check(&w)) return fail("field_lines");
  if (!centre_circle.Check(&w)) return fail("centre_circle");
  if (!goal_posts.Check(&w)) return fail("goal_posts");
  if (!obstacles.Check(&w)) return fail("obstacles");
  return true;
}

Result<PipelineConfig> ReadPipelineConfig(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return text.failure();
  return ParsePipelineConfig(text.value(), path.string());
}

Result<PipelineConfig> ParsePipelineConfig(const std::string& text, const std::string& name, const PipelineConfig& defaults) {
  auto doc = YamlDocument::Parse(text, name);
  if (!doc) return doc.failure();
  YamlReader r(doc->root(), name);
  PipelineConfig c = defaults;
  ReadVisitor v(r);
  config_keys::VisitConfig(c, v);
  if (Status s = r.Finish(); !s) return s.failure();
  std::string why;
  if (!c.Check(&why)) return Error{name + ": " + why};
  return c;
}

std::string FormatPipelineConfig(const PipelineConfig& config) {
  std::ostringstream s;
  s << "%YAML:1.0\n---\n# soccer-vision pipeline config. Every key is optional: a key left out keeps its default.\n";
  PipelineConfig c = config;
  WriteVisitor v(s);
  config_keys::VisitConfig(c, v);
  return s.str();
}

Status WritePipelineConfig(const std::filesystem::path& path, const PipelineConfig& config) {
  return WriteFileAtomically(path, FormatPipelineConfig(config));
}


}  // namespace sv::vision
