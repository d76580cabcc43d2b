#pragma once
// FieldRaster: the carpet's albedo (artificial grass with fine noise and mowing stripes, and the
// painted lines, circle and marks) precomputed on a square grid in field coordinates, with a mip
// pyramid. The renderer samples it with the ground footprint of each pixel, so thin distant lines
// fade smoothly instead of flickering (trilinear filtering).
//
// The raster covers the carpet: |x| <= length/2 + border_strip, |y| <= width/2 + border_strip.
// Paint is a partial mix towards white (Options::paint_mix), so a line keeps the grass texture and
// is only moderately brighter than the grass, as on the artificial turf of the 2015 rules.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "vision/geometry/field_model.h"

namespace sv::vision {

class FieldRaster {
 public:
  struct Options {
    double texel_m = 0.01;          // level-0 grid spacing, m; (0.002, 0.1]
    double paint_mix = 0.45;        // a fully painted texel is mix(grass, paint, paint_mix); [0, 1]
    double stripe_width_m = 0.75;   // mowing stripes along x (bands across the field), m; > 0
    double stripe_contrast = 0.07;  // relative brightness change between stripes; [0, 0.5]
    double fine_noise = 0.14;       // relative brightness noise per texel (grass blades); [0, 0.5]
    bool stripes_along_y = false;   // true: the stripes' bands run along x (stripe index from y)
    double paint_wear = 0.0;        // worn paint: coverage drops by up to this share in patches of
                                    // ~0.3 m (coverage, the alpha, is what remains); [0, 1]
    double grass_hue_shift_deg = 0.0;  // grass hue shift (HSV), + towards blue-green; [-60, 60]
    double grass_saturation = 1.0;     // scale of the grass' HSV saturation; [0, 2]
    double grass_value = 1.0;          // scale of the grass' HSV value; [0.2, 2]
    uint64_t seed = 1;              // of the grass noise
    bool Check(std::string* why = nullptr) const;
  };

  FieldRaster(const FieldDimensions& field, const Options& options);

  double half_x_m() const { return half_x_; }  // carpet extent, m
  double half_y_m() const { return half_y_; }
  bool OnCarpet(double x, double y) const { return x >= -half_x_ && x <= half_x_ && y >= -half_y_ && y <= half_y_; }
  int levels() const { return static_cast<int>(levels_.size()); }
  double texel_m() const { return levels_.front().texel_m; }

  // Linear RGB albedo at field point (x, y), filtered over a square footprint of side footprint_m
  // (trilinear between mip levels; bilinear at level 0 for footprints below a texel).
  void Sample(float x, float y, float footprint_m, float rgb[3]) const;
  // Fraction of the texel at (x, y) covered by paint at level 0, 0..1.
  float PaintCoverage(double x, double y) const;

 private:
  struct Level {
    int w = 0, h = 0;
    float texel_m = 0.01f, inv_texel = 100.0f;
    std::vector<uint16_t> rgba;  // linear R G B in [0, 1] * 65535, A = paint coverage
  };
  void Bilinear(const Level& l, float x, float y, float out[3]) const;

  double half_x_ = 0, half_y_ = 0;
  std::vector<Level> levels_;
};

}  // namespace sv::vision
