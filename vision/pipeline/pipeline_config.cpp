#include "vision/pipeline/pipeline_config.h"

#include <sstream>

#include "vision/core/atomic_file.h"
#include "vision/core/yaml_io.h"

namespace sv::vision {
namespace {

void ReadRange(YamlReader& parent, const std::string& key, HsvRange& range) {
  auto r = parent.Child(key);
  if (!r) return;
  r->Get("h_min", range.h_min, 0, 179);
  r->Get("h_max", range.h_max, 0, 179);
  r->Get("s_min", range.s_min, 0, 255);
  r->Get("s_max", range.s_max, 0, 255);
  r->Get("v_min", range.v_min, 0, 255);
  r->Get("v_max", range.v_max, 0, 255);
  std::string why;
  if (!range.Check(&why)) r->Fail(why.substr(0, why.find(':')), why.substr(why.find(':') + 2));
  parent.Absorb(r->Finish());
}

void WriteRange(std::ostringstream& s, const std::string& key, const HsvRange& r, const char* comment) {
  s << "# " << comment << "\n";
  s << key << ":\n";
  s << "   h_min: " << r.h_min << "\n   h_max: " << r.h_max << "\n";
  s << "   s_min: " << r.s_min << "\n   s_max: " << r.s_max << "\n";
  s << "   v_min: " << r.v_min << "\n   v_max: " << r.v_max << "\n";
}

}  // namespace

bool PipelineConfig::Check(std::string* why) const {
  std::string w;
  if (!green.Check(&w)) { if (why) *why = "green." + w; return false; }
  if (!white.Check(&w)) { if (why) *why = "white." + w; return false; }
  if (!black.Check(&w)) { if (why) *why = "black." + w; return false; }
  return true;
}

Result<PipelineConfig> ReadPipelineConfig(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return Error{text.error()};
  return ParsePipelineConfig(text.value(), path.string());
}

Result<PipelineConfig> ParsePipelineConfig(const std::string& text, const std::string& name,
                                           const PipelineConfig& defaults) {
  auto doc = YamlDocument::Parse(text, name);
  if (!doc) return Error{doc.error()};
  YamlReader r(doc->root(), name);
  PipelineConfig c = defaults;
  ReadRange(r, "green", c.green);
  ReadRange(r, "white", c.white);
  ReadRange(r, "black", c.black);
  if (Status s = r.Finish(); !s) return Error{s.error()};
  std::string why;
  if (!c.Check(&why)) return Error{name + ": " + why};
  return c;
}

std::string FormatPipelineConfig(const PipelineConfig& c) {
  std::ostringstream s;
  s << "%YAML:1.0\n---\n";
  WriteRange(s, "green", c.green, "Field green (OpenCV 8-bit HSV: H 0..179, S and V 0..255).");
  WriteRange(s, "white", c.white, "White: lines, goal posts, ball.");
  WriteRange(s, "black", c.black, "Black: robots' feet (obstacles).");
  return s.str();
}

Status WritePipelineConfig(const std::filesystem::path& path, const PipelineConfig& config) {
  return WriteFileAtomically(path, FormatPipelineConfig(config));
}

}  // namespace sv::vision
