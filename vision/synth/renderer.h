#pragma once
// Renderer: draws a Scene on the field as the robot's camera sees it, through the real camera
// model. One ray per pixel is cast through the camera's undistortion table (the ray of pixel (u, v)
// is (x/z, y/z, 1) from UndistortionLut::RowData), so the lens distortion of the rendered image is
// exactly the camera model's, and Projection::EgoToPixel lands on the rendered objects.
//
// What it draws:
//  - the carpet (FieldRaster: grass, stripes, painted lines, sampled with each pixel's ground
//    footprint so distant lines fade instead of flickering), the hall floor beyond it, walls and
//    ceiling: analytic (a plane hit per pixel);
//  - the scene's primitives (boxes, cylinders, spheres, see-through net panels), culled per image
//    tile: the bounding boxes of each object (Primitive::group), clipped to their part in front of
//    the camera, are projected onto the normalized plane once per frame and tested against each
//    tile's normalized-plane bounds; per pixel, the object's and then each primitive's bounding
//    sphere is tested before the exact intersection. Culling changes no byte of the output
//    (RendererOptions::tile_culling = false is the reference);
//  - the camera robot's own body (OwnBody, scene.h: black feet, shanks, thighs and hip at its ego
//    frame), passed per frame: drawn and culled like the scene's objects, opaque in the id buffer
//    under its reserved ids (IsOwnBodyId), with contact shadows under its feet; it and its torso,
//    arms and head (shadow casters only, Primitive::visible false) cast shadows. Seen when the head
//    pitches down. Without it (the default) only the scene is drawn;
//  - lighting (Illumination): ambient, a directional light and a spotlight with hard cast shadows of
//    every object (own body included) on the ground, contact shadows, vignetting, the sRGB tone
//    curve, lens softness, optional linear motion blur, sensor noise.
// Pixels outside the lens' image circle (invalid in the table) are black with id kIdNone.
//
// Cost: a 640x480 frame takes a median 20-25 ms on one core of a 2.1 GHz EPYC (bench/render_bench.cpp,
// by lighting condition, own body included); building a Renderer (field raster, tile bounds) ~70 ms. Deterministic: the
// same inputs give the same bytes (one thread, noise from Illumination::noise_seed).
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <string>

#include "vision/camera/camera.h"
#include "vision/geometry/field_model.h"
#include "vision/synth/field_raster.h"
#include "vision/synth/illumination.h"
#include "vision/synth/scene.h"

namespace sv::vision {

namespace render_detail {
// Normalized-plane bounds of a culling tile's valid pixel rays.
struct TileBounds {
  float x0, y0, x1, y1;
  bool any = false;
};
}  // namespace render_detail

// The least exposure-scaled irradiance at which the carpet counts as visible: grass then records at
// about V 30 of 255, where a camera still shows it as green.
inline constexpr float kVisibleIrradiance = 0.06f;

struct RenderOutput {
  cv::Mat bgr;         // CV_8UC3, the frame
  cv::Mat object_ids;  // CV_16U, the nearest opaque surface per pixel (scene.h ids; nets are see-through)
  cv::Mat field_mask;  // CV_8U, 255 where the pixel's ray meets the carpet where it is lit (exposure times
                       // irradiance >= kVisibleIrradiance, cast shadows aside), objects on it ignored
};

struct RendererOptions {
  int tile_px = 16;                  // culling tile side, px; [4, 128]
  double lens_blur_sigma_px = 0.55;  // softness of lens and demosaicing (Gaussian sigma), px; [0, 3]
  bool tile_culling = true;          // false: every object is tested in every tile (slow; the reference
                                     // the culling must reproduce exactly)
  FieldRaster::Options field_raster;
  bool Check(std::string* why = nullptr) const;
};

class Renderer {
 public:
  using Options = RendererOptions;

  Renderer(Camera camera, const FieldDimensions& field, const Options& options = {});

  const Camera& camera() const { return camera_; }
  const FieldRaster& field_raster() const { return raster_; }
  const FieldDimensions& field() const { return field_; }

  // Renders the scene for a camera at field_from_camera (camera frame: x right, y down, z along the
  // optical axis; kinematics.h), with the camera robot's own body (MakeOwnBody at the robot's pose;
  // empty: none) among the scene's objects. scene.field must equal the renderer's field.
  RenderOutput Render(const Scene& scene, const Eigen::Isometry3d& field_from_camera, const Illumination& illumination,
                      const OwnBody& own_body = {}) const;

 private:
  using TileBounds = render_detail::TileBounds;
  Camera camera_;
  FieldDimensions field_;
  Options options_;
  FieldRaster raster_;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<TileBounds> tiles_;
  float ray_reach_ = 0.0f;  // the largest |(x, y)| of a valid pixel ray on the normalized plane
};

}  // namespace sv::vision
