// The carpet raster: paint where FieldLines/FieldMarks/the centre circle say, a partial mix towards
// white, and filtering by footprint that fades thin lines smoothly as pixels grow (no flicker).
#include "vision/synth/field_raster.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sv {
namespace {

using vision::FieldRaster;

const FieldRaster& Raster() {
  static const FieldRaster r(vision::FieldDimensions{}, FieldRaster::Options{});
  return r;
}

double Luma(float x, float y, float footprint) {
  float rgb[3];
  Raster().Sample(x, y, footprint, rgb);
  return 0.3 * rgb[0] + 0.6 * rgb[1] + 0.1 * rgb[2];
}

TEST(FieldRasterTest, PaintFollowsTheFieldModel) {
  const FieldRaster& r = Raster();
  EXPECT_NEAR(r.half_x_m(), 5.2, 1e-12);
  EXPECT_NEAR(r.half_y_m(), 3.7, 1e-12);
  EXPECT_EQ(r.PaintCoverage(0.0, 1.0), 1.0f);   // halfway line
  EXPECT_EQ(r.PaintCoverage(0.1, 1.0), 0.0f);   // grass beside it
  EXPECT_EQ(r.PaintCoverage(2.0, 3.0), 1.0f);   // touch line
  EXPECT_EQ(r.PaintCoverage(2.0, 3.04), 0.0f);  // outside its 5 cm
  EXPECT_EQ(r.PaintCoverage(0.75, 0.0), 1.0f);  // centre circle
  EXPECT_EQ(r.PaintCoverage(0.0, 0.75), 1.0f);
  EXPECT_EQ(r.PaintCoverage(0.53, 0.53), 1.0f);  // on the circle at 45 deg
  EXPECT_EQ(r.PaintCoverage(0.45, 0.45), 0.0f);
  EXPECT_EQ(r.PaintCoverage(2.7, 0.0), 1.0f);  // penalty mark
  EXPECT_EQ(r.PaintCoverage(2.7, 0.2), 0.0f);
  EXPECT_EQ(r.PaintCoverage(3.5, 1.0), 1.0f);  // goal area front line
  EXPECT_EQ(r.PaintCoverage(4.9, 3.5), 0.0f);  // border strip
  // A texel across the line's edge is partly painted.
  const float edge = r.PaintCoverage(0.025, 2.0);
  EXPECT_GE(edge, 0.0f);
  EXPECT_LE(edge, 1.0f);
}

TEST(FieldRasterTest, LinesAreOnlyModeratelyBrighterAndFadeWithTheFootprint) {
  // Averaged along the halfway line, to see past the grass noise.
  auto contrast = [](float footprint) {
    double on = 0, off = 0;
    for (int i = 0; i < 200; ++i) {
      const float y = -2.5f + 0.025f * static_cast<float>(i);
      on += Luma(0.0f, y, footprint);
      off += 0.5 * (Luma(-0.3f, y, footprint) + Luma(0.3f, y, footprint));
    }
    return on / off;
  };
  const double sharp = contrast(0.002f);
  EXPECT_GT(sharp, 1.8);  // linear luminance: about +60..+80 8-bit levels on the grass
  EXPECT_LT(sharp, 4.0);  // a partial mix: far from white on green (~6x)
  double previous = sharp;
  for (const float footprint : {0.02f, 0.04f, 0.08f, 0.16f, 0.32f}) {
    const double c = contrast(footprint);
    EXPECT_LT(c, previous + 1e-3) << footprint;
    previous = c;
  }
  EXPECT_LT(previous, 1.25) << "a 5 cm line under a 32 cm pixel has faded to its share of the pixel";
  // Small changes of the footprint change the result smoothly (trilinear, no level jumps).
  for (float f = 0.02f; f < 0.3f; f *= 1.05f) {
    const double a = contrast(f), b = contrast(f * 1.02f);
    EXPECT_NEAR(a, b, 0.02 * a) << f;
  }
}

}  // namespace
}  // namespace sv
