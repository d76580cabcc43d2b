#include "vision/synth/lighting.h"

namespace sv::vision {

const char* ToString(Lighting lighting) {
  switch (lighting) {
    case Lighting::kNormal:
      return "normal";
    case Lighting::kPoor:
      return "poor";
    case Lighting::kNatural:
      return "natural";
    case Lighting::kDark:
      return "dark";
  }
  return "normal";
}

std::optional<Lighting> LightingFromString(std::string_view name) {
  for (const Lighting l : kAllLightings)
    if (name == ToString(l)) return l;
  return std::nullopt;
}

}  // namespace sv::vision
