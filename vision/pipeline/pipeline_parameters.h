#pragma once
// The pipeline config as a flat table of parameters, for editors (the GUI's Parameters and Colours
// panels): every key the config file knows, with its type, range and meaning, read and written by
// its dotted name ("field_lines.canny_low", "green.h_min"). Built from the same key table as
// reading, writing and `config-defaults` (pipeline_config.cpp), so the three cannot drift apart.
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "vision/core/result.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::vision {

enum class ParameterType { kInt, kReal, kBool, kVec3 };

struct ParameterInfo {
  std::string key;              // dotted name: "field_lines.canny_low"; colour ranges "green.h_min"
  std::string section;          // "field_lines", "green"; "" for none
  std::string section_meaning;  // the section's comment
  std::string name;             // the key within its section: "canny_low"
  ParameterType type = ParameterType::kReal;
  double min = 0, max = 0;      // kInt and kReal: the inclusive range
  std::string meaning;          // the key's comment
};

using ParameterValue = std::variant<int, double, bool, Eigen::Vector3d>;

// Every parameter, in the config file's order.
const std::vector<ParameterInfo>& PipelineParameters();
// The entry of `key`; nullptr when there is none.
const ParameterInfo* FindParameter(const std::string& key);

// The value of `key` in `config`; an error naming the key when there is no such key.
Result<ParameterValue> GetParameter(const PipelineConfig& config, const std::string& key);
// Sets `key`: the value must have the key's type (an int is accepted for a real) and lie in its
// range, and the config as a whole must stay valid (canny_low <= canny_high, say); otherwise an
// error naming the key and the problem, and `config` is left as it was.
Status SetParameter(PipelineConfig& config, const std::string& key, const ParameterValue& value);

// "42", "0.25", "on" / "off", "[0, 0, 0.1]": how an editor shows a value.
std::string FormatParameterValue(const ParameterValue& value);
bool SameParameterValue(const ParameterValue& a, const ParameterValue& b);

}  // namespace sv::vision
