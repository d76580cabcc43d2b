#include "vision/geometry/field_file.h"

#include <sstream>

#include "vision/core/atomic_file.h"
#include "vision/core/yaml_io.h"

namespace sv::vision {

Result<FieldDimensions> ReadFieldFile(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return text.failure();
  return ParseFieldFile(text.value(), path.string());
}

Result<FieldDimensions> ParseFieldFile(const std::string& text, const std::string& name) {
  auto doc = YamlDocument::Parse(text, name);
  if (!doc) return doc.failure();
  YamlReader r(doc->root(), name);
  FieldDimensions d;
  r.Get("length_m", d.length_m, 1.0, 30.0);
  r.Get("width_m", d.width_m, 1.0, 20.0);
  r.Get("line_width_m", d.line_width_m, 0.001, 0.2);
  r.Get("centre_circle_diameter_m", d.centre_circle_diameter_m, 0.01, 20.0);
  r.Get("goal_area_length_m", d.goal_area_length_m, 0.01, 15.0);
  r.Get("goal_area_width_m", d.goal_area_width_m, 0.01, 20.0);
  r.Get("penalty_mark_distance_m", d.penalty_mark_distance_m, 0.01, 15.0);
  r.Get("penalty_mark_size_m", d.penalty_mark_size_m, 0.0, 1.0);
  r.Get("goal_width_m", d.goal_width_m, 0.1, 20.0);
  r.Get("goal_height_m", d.goal_height_m, 0.1, 3.0);
  r.Get("goal_depth_m", d.goal_depth_m, 0.0, 5.0);
  r.Get("goal_post_diameter_m", d.goal_post_diameter_m, 0.01, 1.0);
  r.Get("border_strip_m", d.border_strip_m, 0.0, 5.0);
  if (Status s = r.Finish(); !s) return s.failure();
  std::string why;
  if (!d.Check(&why)) {
    const size_t colon = why.find(": ");
    const std::string key = colon == std::string::npos ? why : why.substr(0, colon);
    const std::string detail = colon == std::string::npos ? why : why.substr(colon + 2);
    return CodedError(ErrorCode::kBadValue, name + ": " + why, {name + ": " + key, detail});
  }
  if (!(d.penalty_mark_distance_m < d.length_m / 2)) {
    const std::string m = "must be less than half of length_m";
    return CodedError(ErrorCode::kBadValue, name + ": penalty_mark_distance_m: " + m, {name + ": penalty_mark_distance_m", m});
  }
  return d;
}

std::string FormatFieldFile(const FieldDimensions& d) {
  std::ostringstream s;
  s << "%YAML:1.0\n---\n# The field's dimensions, m (lines by their centre lines; docs/formats.md, \"Field file\").\n";
  auto key = [&](const char* k, double v, const char* comment) { s << k << ": " << FormatDouble(v) << "   # " << comment << "\n"; };
  key("length_m", d.length_m, "between the goal lines");
  key("width_m", d.width_m, "between the touch lines");
  key("line_width_m", d.line_width_m, "painted line width");
  key("centre_circle_diameter_m", d.centre_circle_diameter_m, "centre circle, outer diameter of its centre line");
  key("goal_area_length_m", d.goal_area_length_m, "goal area depth from the goal line");
  key("goal_area_width_m", d.goal_area_width_m, "goal area width");
  key("penalty_mark_distance_m", d.penalty_mark_distance_m, "penalty mark from the goal line");
  key("penalty_mark_size_m", d.penalty_mark_size_m, "arm length of the penalty and centre mark crosses");
  key("goal_width_m", d.goal_width_m, "between the goal posts' centres");
  key("goal_height_m", d.goal_height_m, "crossbar centre above the ground");
  key("goal_depth_m", d.goal_depth_m, "goal depth behind the goal line");
  key("goal_post_diameter_m", d.goal_post_diameter_m, "goal post diameter");
  key("border_strip_m", d.border_strip_m, "carpet beyond the outer lines");
  return s.str();
}

Status WriteFieldFile(const std::filesystem::path& path, const FieldDimensions& field) {
  return WriteFileAtomically(path, FormatFieldFile(field));
}

}  // namespace sv::vision
