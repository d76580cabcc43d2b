#pragma once
// Variety: how far a rendered recording's look departs from the renderer's one tuned look, so that
// detectors can be checked on scenes that look different (docs/formats.md, "Variety"). A look is
// drawn from the recording seed alone, in three independent streams, so any frame can still be
// produced without the others:
//  - per recording (DrawLens): the lens, when no camera is given explicitly;
//  - per block of kCarpetBlockSegments segments (DrawCarpetLook): the carpet (painted line width,
//    paint brightness and wear, grass texture, mowing stripes, grass colour); the field raster is
//    rebuilt once per block;
//  - per segment (DrawSegmentLook): the light (level, colour temperature, directional light and
//    its shadows), the robot's torso height and head pitch range, the other robots' colours and
//    proportions, extra people and white things beyond the carpet, and the motion-blur length range.
// Variety::kNone draws nothing and changes nothing: the recording is byte for byte the one the
// renderer gave before variety existed.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "vision/camera/camera_model.h"
#include "vision/geometry/field_model.h"
#include "vision/synth/field_raster.h"
#include "vision/synth/illumination.h"

namespace sv::vision {

enum class Variety { kNone, kSome, kWide };

const char* ToString(Variety variety);                               // "none", "some", "wide"
std::optional<Variety> VarietyFromString(std::string_view name);    // nullopt for anything else

// Segments per carpet block (one field raster per block: building one costs ~70 ms).
inline constexpr int kCarpetBlockSegments = 4;

// The carpet of one block. Fields as FieldRaster::Options and FieldDimensions::line_width_m.
struct CarpetLook {
  double line_width_m = 0.05;        // painted line width, m; the scene's field (and so the truth) uses it
  double paint_mix = 0.45;           // FieldRaster::Options::paint_mix; [0, 1]
  double paint_wear = 0.0;           // FieldRaster::Options::paint_wear; [0, 1]
  double fine_noise = 0.14;          // grass blade noise; [0, 0.5]
  double stripe_width_m = 0.75;      // mowing stripe width, m; > 0
  double stripe_contrast = 0.07;     // 0: no stripes; [0, 0.5]
  bool stripes_along_y = false;      // stripes' bands run along y (change with x when false)
  double grass_hue_shift_deg = 0.0;  // + towards blue-green, - towards yellow-green; [-60, 60]
  double grass_saturation = 1.0;     // scale of the grass' HSV saturation; [0, 2]
  double grass_value = 1.0;          // scale of the grass' HSV value (brightness); [0.2, 2]
  uint64_t grass_seed = 1;           // FieldRaster::Options::seed
  // Writes the look into raster options (texel size and anything not varied stay).
  void ApplyTo(FieldRaster::Options& raster) const;
};

// The light of one segment, applied on top of DrawIllumination's condition.
struct LightLook {
  double exposure_scale = 1.0;       // multiplies Illumination::exposure; (0, 2]
  double temperature = 0.0;          // warm (+) / cool (-) light: red gain 1 + 0.15 t, blue 1 - 0.15 t; [-1, 1]
  double directional_scale = 1.0;    // multiplies the directional light (conditions that have one); [0, 3]
  bool low_sun = false;              // directional light from (azimuth, elevation) below, with cast shadows
  double sun_azimuth_rad = 0.0;      // field frame, from +x towards +y
  double sun_elevation_rad = 1.0;    // above the horizon, rad; (0, pi/2]
  void ApplyTo(Illumination& il) const;
};

// How the other robots and what stands beyond the carpet vary (GenerateScene). Ranges: each robot
// draws its own value uniformly within [min, max] from a stream seeded by `seed`.
struct SceneVariety {
  bool enabled = false;               // false: GenerateScene draws exactly as without variety
  uint64_t seed = 0;                  // of the variety stream (independent of the scene's own draws)
  double dark_robot_share = 0.0;      // share of robots with black / dark grey bodies; [0, 1]
  double height_scale_min = 1.0, height_scale_max = 1.0;  // robot height (parts' z) scale; [0.5, 1.5]
  double width_scale_min = 1.0, width_scale_max = 1.0;    // torso, hip and shoulder width scale; [0.5, 2]
  double foot_scale_min = 1.0, foot_scale_max = 1.0;      // foot length and width scale; [0.5, 2]
  int extra_people_min = 0, extra_people_max = 0;         // people beyond the carpet, any shirt colour
  int white_things_min = 0, white_things_max = 0;         // white trusses and standing boards beyond the carpet
};

struct SegmentLook {
  LightLook light;
  double torso_height_offset_m = 0.0;  // added to the robot's torso height (all frames of the segment), m
  double pitch_min_rad = 0.25, pitch_max_rad = 0.85;  // range of the head pitch sweep's centre, rad
  SceneVariety scene;
  double blur_min_px = 2.5, blur_max_px = 7.0;  // motion-blur length range (with motion blur on), px
};

// The carpet of block `block` (= segment / kCarpetBlockSegments). kNone: the defaults above with
// line_width_m = field.line_width_m (the raster options are then left untouched by callers).
CarpetLook DrawCarpetLook(Variety variety, uint64_t seed, int64_t block, const FieldDimensions& field);
// The look of segment `segment`. kNone: the defaults above (today's draws).
SegmentLook DrawSegmentLook(Variety variety, uint64_t seed, int64_t segment);

// A lens of the variety set.
struct VarietyLens {
  std::string name;  // "wide150" (DefaultWideAngleCamera), "rational100", "pinhole80"
  CameraModel camera;
};
// The built-in 150 deg rational lens; the same lens with a 1.2x longer focal length (98 deg
// across instead of 118, a crop of the same distortion curve); a near-pinhole lens 80 deg across
// (k1 = -0.06). All 640x480.
VarietyLens VarietyLensByName(const std::string& name);  // throws for an unknown name
// The recording's lens: kNone always wide150; kSome wide150 / rational100 / pinhole80 with
// probabilities 0.5 / 0.3 / 0.2; kWide each a third.
VarietyLens DrawLens(Variety variety, uint64_t seed);

}  // namespace sv::vision
