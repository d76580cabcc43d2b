#include "vision/synth/scene.h"

#include <algorithm>
#include <cmath>

#include "vision/core/error.h"

namespace sv::vision {
namespace {

float SrgbToLinear(int c) {
  const double s = c / 255.0;
  return static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
}

Eigen::Isometry3d At(const Eigen::Vector3d& p, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// A frame at p whose local z axis points along `axis` (for cylinders and net panels).
Eigen::Isometry3d AlongAxis(const Eigen::Vector3d& p, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  return t;
}

Primitive Box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half, const Eigen::Vector3f& albedo, uint16_t id) {
  Primitive p;
  p.shape = Shape::kBox;
  p.field_from_local = pose;
  p.half_size = half;
  p.material.albedo = albedo;
  p.id = id;
  return p;
}

Primitive Cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, const Eigen::Vector3f& albedo,
                   uint16_t id) {
  Primitive p;
  p.shape = Shape::kCylinder;
  p.field_from_local = AlongAxis(0.5 * (a + b), b - a);
  p.half_size = Eigen::Vector3d(radius, radius, 0.5 * (b - a).norm());
  p.material.albedo = albedo;
  p.id = id;
  return p;
}

Primitive Net(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, const Eigen::Vector3d& x_dir, double half_x,
              double half_y, const Eigen::Vector3f& albedo, uint16_t id) {
  Primitive p;
  p.shape = Shape::kNet;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = normal.normalized(), x = x_dir.normalized(), y = z.cross(x);
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = centre;
  p.field_from_local = t;
  p.half_size = Eigen::Vector3d(half_x, half_y, 0.0);
  p.material.albedo = albedo;
  p.material.pattern = Pattern::kNetMesh;
  p.id = id;
  p.casts_shadow = false;
  return p;
}

// Makes the primitives from `first` on one culling group (the first one's id: unique per object).
void GroupFrom(Scene& s, size_t first) {
  if (first >= s.primitives.size()) return;
  const uint16_t group = s.primitives[first].id;
  for (size_t i = first; i < s.primitives.size(); ++i) s.primitives[i].group = group;
}

void AddGoal(Scene& s, double side) {
  const size_t first = s.primitives.size();
  const FieldDimensions& d = s.field;
  const double hx = d.length_m / 2, gy = d.goal_width_m / 2, r = d.goal_post_diameter_m / 2, h = d.goal_height_m;
  const double xb = side * (hx + d.goal_depth_m), xg = side * hx;
  const Eigen::Vector3f white = AlbedoFromSrgb(236, 236, 232), grey = AlbedoFromSrgb(120, 122, 125),
                        net = AlbedoFromSrgb(200, 200, 200);
  for (const double y : {gy, -gy}) {
    SceneGoalPost post;
    post.base_in_field = Eigen::Vector2d(xg, y);
    post.radius_m = r;
    post.height_m = h + r;
    post.id = s.NewId();
    s.primitives.push_back(Cylinder({xg, y, 0.0}, {xg, y, h + r}, r, white, post.id));
    s.contact_shadows.push_back({post.base_in_field, r * 1.3, 0.35});
    s.goal_posts.push_back(post);
  }
  const uint16_t frame = s.NewId();
  s.primitives.push_back(Cylinder({xg, gy + r, h}, {xg, -gy - r, h}, r, white, frame));  // crossbar
  const double fr = 0.02;
  for (const double y : {gy, -gy}) {
    s.primitives.push_back(Cylinder({xb, y, 0.0}, {xb, y, h}, fr, grey, frame));  // back upright
    s.primitives.push_back(Cylinder({xg, y, h}, {xb, y, h}, fr, grey, frame));    // top side bar
    s.primitives.push_back(Cylinder({xg, y, fr}, {xb, y, fr}, fr, grey, frame));  // ground side bar
  }
  s.primitives.push_back(Cylinder({xb, gy, h}, {xb, -gy, h}, fr, grey, frame));    // top back bar
  s.primitives.push_back(Cylinder({xb, gy, fr}, {xb, -gy, fr}, fr, grey, frame));  // ground back bar
  const double xm = 0.5 * (xg + xb), half_depth = 0.5 * d.goal_depth_m;
  s.primitives.push_back(Net({xb, 0, h / 2}, {1, 0, 0}, {0, 1, 0}, gy, h / 2, net, frame));           // back
  s.primitives.push_back(Net({xm, gy, h / 2}, {0, 1, 0}, {1, 0, 0}, half_depth, h / 2, net, frame));  // sides
  s.primitives.push_back(Net({xm, -gy, h / 2}, {0, 1, 0}, {1, 0, 0}, half_depth, h / 2, net, frame));
  s.primitives.push_back(Net({xm, 0, h}, {0, 0, 1}, {1, 0, 0}, half_depth, gy, net, frame));  // top
  GroupFrom(s, first);
}

// A box part of a robot: centre and half extents in the robot's ego frame, pitched about its y axis.
Eigen::Isometry3d AddPart(std::vector<Primitive>& out, const Eigen::Isometry3d& field_from_robot,
                          const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Vector3f& albedo,
                          uint16_t id, double pitch = 0.0) {
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  local.translation() = centre;
  local.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  out.push_back(Box(field_from_robot * local, half, albedo, id));
  return field_from_robot * local;
}

// One leg of a robot (foot, shank, thigh; side +1 left, -1 right) with its foot's contact shadow;
// returns field_from_foot. Shared by other robots and the camera robot's own body.
Eigen::Isometry3d AddLeg(std::vector<Primitive>& out, std::vector<ContactShadow>& shadows,
                         const Eigen::Isometry3d& field_from_robot, double side, const RobotLook& look,
                         const Eigen::Vector3d& foot_half, uint16_t foot_id, uint16_t body_id) {
  const Eigen::Vector3f black = AlbedoFromSrgb(16, 16, 18);
  const double foot_y = std::max(0.07 * look.width_scale, foot_half.y() + 0.015), hs = look.height_scale;
  const double fx = 0.02 + side * look.stride_m / 2;
  const Eigen::Isometry3d field_from_foot =
      AddPart(out, field_from_robot, {fx, side * foot_y, foot_half.z()}, foot_half, black, foot_id);
  shadows.push_back({field_from_foot.translation().head<2>(), 0.09, 0.45});
  AddPart(out, field_from_robot, {fx - 0.02, side * foot_y, 0.145 * hs}, {0.035, 0.035, 0.105 * hs},
          look.limb_albedo, body_id);  // shank
  AddPart(out, field_from_robot, {0.5 * fx - 0.01, side * foot_y, 0.345 * hs}, {0.04, 0.045, 0.1 * hs},
          look.body_albedo, body_id);  // thigh
  return field_from_foot;
}

void AddHip(std::vector<Primitive>& out, const Eigen::Isometry3d& field_from_robot, const RobotLook& look,
            uint16_t body_id) {
  AddPart(out, field_from_robot, {0.0, 0.0, 0.47 * look.height_scale}, {0.06, 0.11 * look.width_scale, 0.03},
          look.limb_albedo, body_id);
}

}  // namespace

Eigen::Vector3f AlbedoFromSrgb(int r, int g, int b) { return {SrgbToLinear(r), SrgbToLinear(g), SrgbToLinear(b)}; }

uint16_t Scene::NewId() {
  SV_REQUIRE(next_id < 65535, "too many scene objects");
  return next_id++;
}

Scene MakeFieldScene(const FieldDimensions& field) {
  std::string why;
  SV_REQUIRE(field.Check(&why), why);
  Scene s;
  s.field = field;
  s.hall.half_x_m = field.length_m / 2 + field.border_strip_m + 3.0;
  s.hall.half_y_m = field.width_m / 2 + field.border_strip_m + 3.0;
  s.hall.height_m = 6.0;
  AddGoal(s, -1.0);  // own goal first: GoalPostPositions() order
  AddGoal(s, 1.0);
  return s;
}

int AddBall(Scene& scene, const Eigen::Vector2d& ground, const BallLook& look) {
  SV_REQUIRE(look.radius_m > 0.0, "ball radius must be positive");
  SceneBall b;
  b.center_in_field = Eigen::Vector3d(ground.x(), ground.y(), look.radius_m);
  b.radius_m = look.radius_m;
  b.id = scene.NewId();
  Primitive p;
  p.shape = Shape::kSphere;
  p.field_from_local = Eigen::Isometry3d::Identity();
  p.field_from_local.linear() = look.orientation;
  p.field_from_local.translation() = b.center_in_field;
  p.half_size = Eigen::Vector3d::Constant(look.radius_m);
  p.material.albedo = AlbedoFromSrgb(240, 240, 238);
  p.material.pattern = Pattern::kBallPatches;
  p.material.patch_albedo = look.patch_albedo;
  p.material.patch_radius_rad = static_cast<float>(look.patch_radius_rad);
  p.id = b.id;
  p.group = b.id;
  scene.primitives.push_back(p);
  scene.contact_shadows.push_back({ground, look.radius_m * 0.9, 0.75});
  scene.balls.push_back(b);
  return static_cast<int>(scene.balls.size()) - 1;
}

int AddRobot(Scene& scene, const FieldPose& pose, const RobotLook& look) {
  SceneRobot r;
  r.pose = pose;
  r.body_id = scene.NewId();
  const size_t first = scene.primitives.size();
  const Eigen::Isometry3d field_from_robot = pose.FieldFromEgo3d();
  auto part = [&](const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Vector3f& albedo,
                  double pitch = 0.0) {
    AddPart(scene.primitives, field_from_robot, centre, half, albedo, r.body_id, pitch);
  };
  SV_REQUIRE(look.height_scale >= 0.5 && look.height_scale <= 1.5 && look.width_scale >= 0.5 && look.width_scale <= 2,
             "robot look: height_scale must be in [0.5, 1.5], width_scale in [0.5, 2]");
  SV_REQUIRE((look.foot_half_size.array() > 0).all(), "robot look: foot_half_size must be positive");
  r.foot_half_size = look.foot_half_size;
  const double hs = look.height_scale, arm_y = 0.155 * look.width_scale;
  for (int i = 0; i < 2; ++i) {
    const size_t f = static_cast<size_t>(i);
    const double side = i == 0 ? 1.0 : -1.0;  // left, right
    r.foot_ids[f] = scene.NewId();
    r.field_from_foot[f] = AddLeg(scene.primitives, scene.contact_shadows, field_from_robot, side, look,
                                  r.foot_half_size, r.foot_ids[f], r.body_id);
    part({0.0, side * arm_y, 0.58 * hs}, {0.03, 0.03, 0.16 * hs}, look.body_albedo, side * look.arm_swing_rad);  // arm
    part({0.0, side * arm_y, 0.70 * hs}, {0.033, 0.033, 0.04 * hs}, look.marker_albedo, side * look.arm_swing_rad);
  }
  AddHip(scene.primitives, field_from_robot, look, r.body_id);
  part({0.0, 0.0, 0.63 * hs}, {0.07, 0.12 * look.width_scale, 0.13 * hs}, look.body_albedo);  // torso
  part({0.0, 0.0, 0.78 * hs}, {0.025, 0.025, 0.02 * hs}, look.limb_albedo);                   // neck
  part({0.0, 0.0, 0.86 * hs}, {0.055, 0.065, 0.06 * hs}, look.body_albedo);                   // head
  part({0.05, 0.0, 0.87 * hs}, {0.01, 0.025, 0.015 * hs}, look.limb_albedo);                  // camera bezel
  GroupFrom(scene, first);
  scene.robots.push_back(r);
  return static_cast<int>(scene.robots.size()) - 1;
}

OwnBody MakeOwnBody(const FieldPose& pose, const RobotLook& look) {
  SV_REQUIRE(std::abs(look.stride_m) <= 0.06, "own body: |stride_m| must be <= 0.06 (inside the body mask)");
  OwnBody b;
  const Eigen::Isometry3d field_from_robot = pose.FieldFromEgo3d();
  const std::array<uint16_t, 2> foot_ids{kIdOwnFootLeft, kIdOwnFootRight};
  for (size_t f = 0; f < 2; ++f)
    b.field_from_foot[f] = AddLeg(b.primitives, b.contact_shadows, field_from_robot, f == 0 ? 1.0 : -1.0, look,
                                  b.foot_half_size, foot_ids[f], kIdOwnLegs);
  AddHip(b.primitives, field_from_robot, look, kIdOwnLegs);
  const size_t legs = b.primitives.size();
  // The upper half as AddRobot's (arms hanging, head level): shadows only.
  for (const double side : {1.0, -1.0})
    AddPart(b.primitives, field_from_robot, {0.0, side * 0.155, 0.58}, {0.03, 0.03, 0.16}, look.body_albedo,
            kIdOwnLegs);
  AddPart(b.primitives, field_from_robot, {0.0, 0.0, 0.63}, {0.07, 0.12, 0.13}, look.body_albedo, kIdOwnLegs);
  AddPart(b.primitives, field_from_robot, {0.0, 0.0, 0.78}, {0.025, 0.025, 0.02}, look.limb_albedo, kIdOwnLegs);
  AddPart(b.primitives, field_from_robot, {0.0, 0.0, 0.86}, {0.055, 0.065, 0.06}, look.body_albedo, kIdOwnLegs);
  // Two culling groups (no scene object uses these values: scene groups are ids >= 16): the legs,
  // and the shadow casters, which the renderer then never tests against camera rays.
  for (size_t i = 0; i < b.primitives.size(); ++i) {
    b.primitives[i].group = i < legs ? kIdOwnLegs : kIdOwnLegs + 1;
    b.primitives[i].visible = i < legs;
  }
  return b;
}

void AddPerson(Scene& scene, const Eigen::Vector2d& g, double yaw, double h, const Eigen::Vector3f& shirt,
               const Eigen::Vector3f& trousers) {
  const uint16_t id = scene.NewId();
  const size_t first = scene.primitives.size();
  const Eigen::Isometry3d field_from_person = At({g.x(), g.y(), 0.0}, yaw);
  const Eigen::Vector3f skin = AlbedoFromSrgb(205, 160, 130), shoes = AlbedoFromSrgb(60, 55, 55);
  auto at = [&](double x, double y, double z) { return Eigen::Vector3d(field_from_person * Eigen::Vector3d(x, y, z)); };
  for (const double side : {1.0, -1.0}) {
    scene.primitives.push_back(Box(field_from_person * At({0.05, side * 0.1, 0.04}), {0.14, 0.055, 0.04}, shoes, id));
    scene.primitives.push_back(Cylinder(at(0, side * 0.1, 0.07), at(0, side * 0.1, 0.47 * h), 0.065, trousers, id));
    scene.primitives.push_back(Cylinder(at(0, side * 0.25, 0.46 * h), at(0, side * 0.25, 0.81 * h), 0.045, shirt, id));
  }
  scene.primitives.push_back(Box(field_from_person * At({0, 0, 0.645 * h}), {0.12, 0.2, 0.175 * h}, shirt, id));
  Primitive head;
  head.shape = Shape::kSphere;
  head.field_from_local = At(at(0, 0, h - 0.065 * h));
  head.half_size = Eigen::Vector3d::Constant(0.065 * h);
  head.material.albedo = skin;
  head.id = id;
  scene.primitives.push_back(head);
  GroupFrom(scene, first);
}

void AddBox(Scene& scene, const Eigen::Vector2d& g, double yaw, const Eigen::Vector3d& size,
            const Eigen::Vector3f& albedo, double lift_m) {
  const uint16_t id = scene.NewId();
  scene.primitives.push_back(Box(At({g.x(), g.y(), lift_m + size.z() / 2}, yaw), size / 2, albedo, id));
  scene.primitives.back().group = id;
}

}  // namespace sv::vision
