#include "vision/synth/scene.h"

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
                  uint16_t id, double pitch = 0.0) {
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = centre;
    local.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    scene.primitives.push_back(Box(field_from_robot * local, half, albedo, id));
    return field_from_robot * local;
  };
  const Eigen::Vector3f black = AlbedoFromSrgb(16, 16, 18);
  const double foot_y = 0.07;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1.0 : -1.0;  // left, right
    const double fx = 0.02 + side * look.stride_m / 2;
    r.foot_ids[static_cast<size_t>(i)] = scene.NewId();
    r.field_from_foot[static_cast<size_t>(i)] =
        part({fx, side * foot_y, r.foot_half_size.z()}, r.foot_half_size, black, r.foot_ids[static_cast<size_t>(i)]);
    const Eigen::Vector3d c = r.field_from_foot[static_cast<size_t>(i)].translation();
    scene.contact_shadows.push_back({c.head<2>(), 0.09, 0.45});
    part({fx - 0.02, side * foot_y, 0.145}, {0.035, 0.035, 0.105}, look.limb_albedo, r.body_id);     // shank
    part({0.5 * fx - 0.01, side * foot_y, 0.345}, {0.04, 0.045, 0.1}, look.body_albedo, r.body_id);  // thigh
    part({0.0, side * 0.155, 0.58}, {0.03, 0.03, 0.16}, look.body_albedo, r.body_id, side * look.arm_swing_rad);  // arm
    part({0.0, side * 0.155, 0.70}, {0.033, 0.033, 0.04}, look.marker_albedo, r.body_id, side * look.arm_swing_rad);
  }
  part({0.0, 0.0, 0.47}, {0.06, 0.11, 0.03}, look.limb_albedo, r.body_id);     // hip
  part({0.0, 0.0, 0.63}, {0.07, 0.12, 0.13}, look.body_albedo, r.body_id);     // torso
  part({0.0, 0.0, 0.78}, {0.025, 0.025, 0.02}, look.limb_albedo, r.body_id);   // neck
  part({0.0, 0.0, 0.86}, {0.055, 0.065, 0.06}, look.body_albedo, r.body_id);   // head
  part({0.05, 0.0, 0.87}, {0.01, 0.025, 0.015}, look.limb_albedo, r.body_id);  // camera bezel
  GroupFrom(scene, first);
  scene.robots.push_back(r);
  return static_cast<int>(scene.robots.size()) - 1;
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
