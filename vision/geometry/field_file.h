#pragma once
// The field file (OpenCV FileStorage YAML, docs/formats.md "Field file"): the dimensions of a real
// venue's field, so projected lines and calibration clicks use the field a team actually plays on
// instead of the rule book's. Every key optional (a key left out keeps the KidSize default of
// FieldDimensions); unknown keys and out-of-range values are errors naming the key. Keys are
// FieldDimensions' field names: length_m, width_m, line_width_m, centre_circle_diameter_m,
// goal_area_length_m, goal_area_width_m, penalty_mark_distance_m, penalty_mark_size_m,
// goal_width_m, goal_height_m, goal_depth_m, goal_post_diameter_m, border_strip_m.
#include <filesystem>
#include <string>

#include "vision/core/result.h"
#include "vision/geometry/field_model.h"

namespace sv::vision {

Result<FieldDimensions> ReadFieldFile(const std::filesystem::path& path);
Result<FieldDimensions> ParseFieldFile(const std::string& text, const std::string& name);
std::string FormatFieldFile(const FieldDimensions& field);  // every key, with a comment each
Status WriteFieldFile(const std::filesystem::path& path, const FieldDimensions& field);  // atomic

}  // namespace sv::vision
