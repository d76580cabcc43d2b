#include "tests/support/synth_view.h"

#include "vision/camera/camera.h"
#include "vision/geometry/kinematics.h"

namespace sv::test {

const vision::Renderer& SharedRenderer() {
  static const vision::Renderer renderer(vision::Camera(vision::DefaultWideAngleCamera()), vision::FieldDimensions{});
  return renderer;
}

vision::Illumination CleanLighting() {
  vision::Illumination il;
  il.noise_sigma = 0.0f;
  il.noise_shot = 0.0f;
  il.vignetting = 0.0f;
  return il;
}

SynthView RenderView(vision::Scene scene, const vision::FieldPose& pose, double yaw, double pitch,
                     const vision::Illumination& illumination, const vision::RobotLook& own_look) {
  SynthView v;
  v.scene = std::move(scene);
  v.pose = pose;
  v.state.head_yaw_rad = yaw;
  v.state.head_pitch_rad = pitch;
  v.ego_from_camera = vision::EgoFromCamera(vision::RobotDescription{}, v.state);
  v.field_from_camera = pose.FieldFromEgo3d() * v.ego_from_camera;
  v.own_body = vision::MakeOwnBody(pose, own_look);
  v.out = SharedRenderer().Render(v.scene, v.field_from_camera, illumination, v.own_body);
  v.truth = vision::BuildFrameTruth(v.scene, v.projection(), pose, v.out);
  return v;
}

}  // namespace sv::test
