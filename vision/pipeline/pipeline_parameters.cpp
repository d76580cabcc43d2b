#include "vision/pipeline/pipeline_parameters.h"

#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "vision/pipeline/pipeline_config_keys.h"

namespace sv::vision {
namespace {

using config_keys::VisitConfig;

// Visits every key with its dotted name, type, range and a pointer to its value in the config.
class KeyVisitor {
 public:
  using Callback = std::function<void(const ParameterInfo&, void* value)>;
  explicit KeyVisitor(Callback cb) : cb_(std::move(cb)) {}
  void Range(const std::string& key, HsvRange& r, const char* comment) {
    section_ = key;
    section_meaning_ = comment;
    Int("h_min", r.h_min, 0, 179, "lowest hue (h_min > h_max wraps around 180)");
    Int("h_max", r.h_max, 0, 179, "highest hue");
    Int("s_min", r.s_min, 0, 255, "lowest saturation");
    Int("s_max", r.s_max, 0, 255, "highest saturation");
    Int("v_min", r.v_min, 0, 255, "lowest value (brightness)");
    Int("v_max", r.v_max, 0, 255, "highest value (brightness)");
    section_.clear();
  }
  void Section(const std::string& key, const char* comment, const std::function<void()>& body) {
    section_ = key;
    section_meaning_ = comment;
    body();
    section_.clear();
  }
  void Int(const std::string& key, int& v, int lo, int hi, const char* comment) { Emit(key, ParameterType::kInt, lo, hi, comment, &v); }
  void Bool(const std::string& key, bool& v, const char* comment) { Emit(key, ParameterType::kBool, 0, 1, comment, &v); }
  void Real(const std::string& key, double& v, double lo, double hi, const char* comment) {
    Emit(key, ParameterType::kReal, lo, hi, comment, &v);
  }
  void Vec3(const std::string& key, Eigen::Vector3d& v, const char* comment) { Emit(key, ParameterType::kVec3, 0, 0, comment, &v); }

 private:
  void Emit(const std::string& name, ParameterType type, double lo, double hi, const char* comment, void* value) {
    ParameterInfo info;
    info.key = section_.empty() ? name : section_ + "." + name;
    info.section = section_;
    info.section_meaning = section_.empty() ? "" : section_meaning_;
    info.name = name;
    info.type = type;
    info.min = lo;
    info.max = hi;
    info.meaning = comment;
    cb_(info, value);
  }
  Callback cb_;
  std::string section_, section_meaning_;
};

// Every key with where its value lies inside a PipelineConfig (a byte offset: the key table names
// members of the config itself, so the offsets are the same in every config), found once.
struct Entry {
  ParameterInfo info;
  std::ptrdiff_t offset = 0;
};

const std::vector<Entry>& Entries() {
  static const std::vector<Entry> entries = [] {
    std::vector<Entry> out;
    PipelineConfig c;
    const char* base = reinterpret_cast<const char*>(&c);
    KeyVisitor v([&](const ParameterInfo& info, void* value) {
      out.push_back({info, static_cast<const char*>(value) - base});
      SV_REQUIRE(out.back().offset >= 0 && out.back().offset < static_cast<std::ptrdiff_t>(sizeof(PipelineConfig)),
                 info.key + ": the key table must name members of the config");
    });
    VisitConfig(c, v);
    return out;
  }();
  return entries;
}

const Entry* FindEntry(const std::string& key) {
  static const std::unordered_map<std::string, size_t> index = [] {
    std::unordered_map<std::string, size_t> m;
    for (size_t i = 0; i < Entries().size(); ++i) m.emplace(Entries()[i].info.key, i);
    return m;
  }();
  const auto it = index.find(key);
  return it == index.end() ? nullptr : &Entries()[it->second];
}

void* Slot(PipelineConfig& c, const Entry& e) { return reinterpret_cast<char*>(&c) + e.offset; }

Error NoSuchParameter(const std::string& key) {
  return CodedError(ErrorCode::kUnknownKey, key + ": no such pipeline parameter", {key});
}

}  // namespace

const std::vector<ParameterInfo>& PipelineParameters() {
  static const std::vector<ParameterInfo> table = [] {
    std::vector<ParameterInfo> out;
    for (const Entry& e : Entries()) out.push_back(e.info);
    return out;
  }();
  return table;
}

const ParameterInfo* FindParameter(const std::string& key) {
  const Entry* e = FindEntry(key);
  return e ? &PipelineParameters()[static_cast<size_t>(e - Entries().data())] : nullptr;
}

Result<ParameterValue> GetParameter(const PipelineConfig& config, const std::string& key) {
  const Entry* e = FindEntry(key);
  if (!e) return NoSuchParameter(key);
  const void* value = reinterpret_cast<const char*>(&config) + e->offset;
  switch (e->info.type) {
    case ParameterType::kInt: return ParameterValue(*static_cast<const int*>(value));
    case ParameterType::kReal: return ParameterValue(*static_cast<const double*>(value));
    case ParameterType::kBool: return ParameterValue(*static_cast<const bool*>(value));
    case ParameterType::kVec3: return ParameterValue(*static_cast<const Eigen::Vector3d*>(value));
  }
  return NoSuchParameter(key);
}

Status SetParameter(PipelineConfig& config, const std::string& key, const ParameterValue& value) {
  const Entry* entry = FindEntry(key);
  if (!entry) return NoSuchParameter(key);
  PipelineConfig candidate = config;
  std::string problem;
  [&](const ParameterInfo& info, void* slot) {
    auto range = [&](double x) {
      if (!std::isfinite(x) || x < info.min || x > info.max)
        problem = "must be in [" + FormatParameterValue(info.min) + ", " + FormatParameterValue(info.max) + "]";
      return problem.empty();
    };
    switch (info.type) {
      case ParameterType::kInt:
        if (!std::holds_alternative<int>(value)) problem = "expected a whole number";
        else if (range(std::get<int>(value))) *static_cast<int*>(slot) = std::get<int>(value);
        break;
      case ParameterType::kReal: {
        const double x = std::holds_alternative<int>(value) ? std::get<int>(value)
                         : std::holds_alternative<double>(value) ? std::get<double>(value) : std::nan("");
        if (!std::holds_alternative<int>(value) && !std::holds_alternative<double>(value)) problem = "expected a number";
        else if (range(x)) *static_cast<double*>(slot) = x;
        break;
      }
      case ParameterType::kBool:
        if (!std::holds_alternative<bool>(value)) problem = "expected on or off";
        else *static_cast<bool*>(slot) = std::get<bool>(value);
        break;
      case ParameterType::kVec3:
        if (!std::holds_alternative<Eigen::Vector3d>(value) || !std::get<Eigen::Vector3d>(value).allFinite()) problem = "expected three finite numbers";
        else *static_cast<Eigen::Vector3d*>(slot) = std::get<Eigen::Vector3d>(value);
        break;
    }
  }(entry->info, Slot(candidate, *entry));
  if (problem.empty()) candidate.Check(&problem);
  if (!problem.empty()) return CodedError(ErrorCode::kBadValue, key + ": " + problem, {key, problem});
  config = std::move(candidate);
  return Ok();
}

std::string FormatParameterValue(const ParameterValue& value) {
  auto real = [](double v) {
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
  };
  if (std::holds_alternative<int>(value)) return std::to_string(std::get<int>(value));
  if (std::holds_alternative<double>(value)) return real(std::get<double>(value));
  if (std::holds_alternative<bool>(value)) return std::get<bool>(value) ? "on" : "off";
  const Eigen::Vector3d& v = std::get<Eigen::Vector3d>(value);
  return "[" + real(v.x()) + ", " + real(v.y()) + ", " + real(v.z()) + "]";
}

bool SameParameterValue(const ParameterValue& a, const ParameterValue& b) {
  if (a.index() != b.index()) return false;
  if (std::holds_alternative<Eigen::Vector3d>(a)) return std::get<Eigen::Vector3d>(a) == std::get<Eigen::Vector3d>(b);
  return a == b;
}

}  // namespace sv::vision
