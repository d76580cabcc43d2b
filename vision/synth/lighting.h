#pragma once
// The lighting conditions the renderer produces (paper, Fig. "various lighting conditions"): the
// same scene and the same detector parameters under each.
//   normal:  even hall lighting from above;
//   poor:    dim and noisy;
//   natural: daylight through windows: uneven, a strong gradient across the field, hard shadows;
//   dark:    no ambient light, one spotlight.
#include <array>
#include <optional>
#include <string_view>

namespace sv::vision {

enum class Lighting { kNormal, kPoor, kNatural, kDark };

inline constexpr std::array<Lighting, 4> kAllLightings = {Lighting::kNormal, Lighting::kPoor, Lighting::kNatural,
                                                          Lighting::kDark};

// "normal", "poor", "natural", "dark" (the names in metadata.jsonl and ground_truth.jsonl).
const char* ToString(Lighting lighting);
std::optional<Lighting> LightingFromString(std::string_view name);

}  // namespace sv::vision
