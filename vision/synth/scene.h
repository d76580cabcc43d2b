#pragma once
// Scene: what the renderer draws besides the ground and the hall (those are analytic), in field
// coordinates (field_model.h: origin at the centre mark, x towards the opponent goal, z up; m).
// Objects are built from a few primitive shapes (boxes, cylinders, spheres, net panels); each
// primitive carries the id it writes into the renderer's object-id buffer, and the ids of the
// objects the ground truth reports (balls, goal posts, robot feet) are kept with them.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "vision/geometry/field_model.h"

namespace sv::vision {

// Reserved values of the object-id buffer (CV_16U); scene objects get ids from kFirstObjectId on.
inline constexpr uint16_t kIdNone = 0;          // outside the lens' image circle
inline constexpr uint16_t kIdCarpet = 1;        // the field carpet (grass and painted lines)
inline constexpr uint16_t kIdFloor = 2;         // the hall floor beyond the carpet
inline constexpr uint16_t kIdWall = 3;          // walls and ceiling
inline constexpr uint16_t kIdOwnFootLeft = 4;   // the camera robot's own body (OwnBody): left foot,
inline constexpr uint16_t kIdOwnFootRight = 5;  //   right foot,
inline constexpr uint16_t kIdOwnLegs = 6;       //   shanks, thighs and hip
inline constexpr uint16_t kFirstObjectId = 16;
// True for the ids of the camera robot's own body (kIdOwnFootLeft..kIdOwnLegs).
inline constexpr bool IsOwnBodyId(uint16_t id) { return id >= kIdOwnFootLeft && id <= kIdOwnLegs; }

enum class Shape : uint8_t {
  kBox,       // local axis-aligned box, half extents half_size
  kCylinder,  // axis = local z; radius half_size.x(), half length half_size.z(); capped
  kSphere,    // radius half_size.x()
  kNet,       // a net panel in the local plane z = 0, |x| <= half_size.x(), |y| <= half_size.y();
              // see-through: blended over what lies behind it, not written to the id buffer
};

enum class Pattern : uint8_t {
  kSolid,
  kBallPatches,  // 12 round patches of patch_albedo at the icosahedron's vertices (local frame)
  kNetMesh,      // nets: strands of albedo on a square mesh (see Renderer)
};

// Linear RGB albedo of an 8-bit sRGB display colour (how colours are picked).
Eigen::Vector3f AlbedoFromSrgb(int r, int g, int b);

struct Material {
  Eigen::Vector3f albedo{0.8f, 0.8f, 0.8f};  // linear RGB
  Pattern pattern = Pattern::kSolid;
  Eigen::Vector3f patch_albedo{0.02f, 0.02f, 0.02f};
  float patch_radius_rad = 0.3f;  // kBallPatches: angular radius of a patch
};

struct Primitive {
  Shape shape = Shape::kBox;
  Eigen::Isometry3d field_from_local = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_size{0.1, 0.1, 0.1};  // m, meaning per Shape
  Material material;
  uint16_t id = kFirstObjectId;  // written to the id buffer where it is the nearest surface
  bool casts_shadow = true;
  bool visible = true;  // false: seen by no camera ray, only casts shadows (the own body's upper half)
  // Consecutive primitives with equal group form one object for culling (one bounding sphere);
  // only speed depends on it. The builders below give each object its own group.
  uint16_t group = 0;
};

struct SceneBall {
  Eigen::Vector3d center_in_field{0, 0, 0.1};
  double radius_m = 0.1;
  uint16_t id = 0;
};

struct SceneRobot {
  FieldPose pose;                          // the robot's ego frame (ground, between the feet)
  std::array<uint16_t, 2> foot_ids{0, 0};  // left, right
  std::array<Eigen::Isometry3d, 2> field_from_foot{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Vector3d foot_half_size{0.1, 0.05, 0.02};  // m
  uint16_t body_id = 0;
};

struct SceneGoalPost {
  Eigen::Vector2d base_in_field{0, 0};  // centre of the post on the ground
  double radius_m = 0.05, height_m = 1.25;
  uint16_t id = 0;
};

// A soft darkening of the ground around a contact point (under balls, feet, posts): the ground's
// irradiance is multiplied by 1 - strength * (f(d) - f(4r)) / (1 - f(4r)) with
// f(d) = (r^2 / (r^2 + d^2))^1.5, d the distance from center; nothing beyond d = 4r.
struct ContactShadow {
  Eigen::Vector2d center{0, 0};
  double radius_m = 0.1;
  double strength = 0.6;
};

// The hall around the carpet: floor to the walls at |x| = half_x, |y| = half_y, ceiling at height.
struct Hall {
  double half_x_m = 8.0, half_y_m = 6.5, height_m = 6.0;
};

struct Scene {
  FieldDimensions field;
  Hall hall;
  std::vector<Primitive> primitives;
  std::vector<SceneBall> balls;
  std::vector<SceneRobot> robots;         // other robots (not the one carrying the camera)
  std::vector<SceneGoalPost> goal_posts;  // GoalPostPositions() order
  std::vector<ContactShadow> contact_shadows;
  uint16_t next_id = kFirstObjectId;
  uint16_t NewId();
};

// The field's fixed furniture: the hall (walls 3 m beyond the carpet) and both goals (white posts
// and crossbar, grey back frame, grey nets).
Scene MakeFieldScene(const FieldDimensions& field);

// Appearance of a ball: white with 12 round patches of patch_colour (linear RGB).
struct BallLook {
  double radius_m = 0.1;                                      // FIFA size 4: ~0.1 m
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  // field_from_ball rotation (pattern)
  Eigen::Vector3f patch_albedo{0.02f, 0.02f, 0.02f};
  double patch_radius_rad = 0.3;  // angular radius of a patch (0.3: ~27 % covered)
};
// Adds a ball resting on the ground at ground_in_field; returns its index in scene.balls.
int AddBall(Scene& scene, const Eigen::Vector2d& ground_in_field, const BallLook& look = {});

// Appearance of another robot: ~0.9 m tall, light body, black feet (0.2 x 0.1 x 0.04 m), at the
// default proportions (scales 1); MakeOwnBody uses only the colours and the stride.
struct RobotLook {
  Eigen::Vector3f body_albedo{0.75f, 0.75f, 0.75f};
  Eigen::Vector3f limb_albedo{0.5f, 0.5f, 0.5f};
  Eigen::Vector3f marker_albedo{0.05f, 0.6f, 0.8f};  // team marker (arms)
  double stride_m = 0.0;                             // left foot ahead by this much (walking)
  double arm_swing_rad = 0.0;
  double height_scale = 1.0;  // AddRobot: heights of the legs, body and head (centres and extents); [0.5, 1.5]
  double width_scale = 1.0;   // AddRobot: width of torso and hip, spread of the arms and legs; [0.5, 2]
  Eigen::Vector3d foot_half_size{0.1, 0.05, 0.02};  // AddRobot: the feet (SceneRobot::foot_half_size), m
};
// Adds a robot standing at pose (its ego frame); returns its index in scene.robots.
int AddRobot(Scene& scene, const FieldPose& pose, const RobotLook& look = {});

// The camera robot's own body as its camera sees it: the legs of AddRobot's robot (black feet,
// shanks, thighs, hip) at the robot's ego frame (origin on the floor under the torso, x forward,
// y left), plus its torso, arms and head upright as shadow casters only (Primitive::visible false:
// they lie behind, around and above the camera, which would otherwise look out of its own head).
// Every visible part lies in the ego box x in [-0.11, 0.15], |y| <= 0.12, z in [0, 0.50] m for
// |stride_m| <= 0.06, inside the pipeline's default body mask (BodyMaskOptions: x [-0.14, 0.18],
// |y| <= 0.18, z [0, 0.55]) with >= 3 cm to spare. The camera (~0.81 m up, 0.05 m forward at zero
// head pitch) sees it when the head pitches down (from ~0.7 rad; the feet at zero yaw from ~0.75).
// Ids are the reserved kIdOwnFootLeft, kIdOwnFootRight and kIdOwnLegs (IsOwnBodyId), so it is never
// one of Scene::robots; it is an ordinary opaque occluder in the id buffer and casts shadows like
// any object. The renderer draws it per frame (Renderer::Render's own_body): it moves with the
// robot while the scene stays.
struct OwnBody {
  std::vector<Primitive> primitives;           // field frame: the legs, then the shadow-only upper half
  std::vector<ContactShadow> contact_shadows;  // under the feet
  std::array<Eigen::Isometry3d, 2> field_from_foot{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Vector3d foot_half_size{0.1, 0.05, 0.02};  // m (left, right foot boxes at field_from_foot)
  bool empty() const { return primitives.empty(); }
};

// Builds the own body of the camera robot whose ego frame is at pose. look: body_albedo for the
// thighs, limb_albedo for the shanks and hip, stride_m (the left foot that far ahead of the right,
// walking; |stride_m| <= 0.06); the team marker and arm swing are unused.
OwnBody MakeOwnBody(const FieldPose& pose, const RobotLook& look = {});

// A person outside the field: shoes, legs, shirt, arms, head; height_m ~1.6..1.9.
void AddPerson(Scene& scene, const Eigen::Vector2d& ground_in_field, double yaw_rad, double height_m,
               const Eigen::Vector3f& shirt_albedo, const Eigen::Vector3f& trousers_albedo);

// A box standing on the floor (clutter: boards, crates, tables): centre of its base, yaw, full size.
void AddBox(Scene& scene, const Eigen::Vector2d& ground_in_field, double yaw_rad, const Eigen::Vector3d& size_m,
            const Eigen::Vector3f& albedo, double lift_m = 0.0);

}  // namespace sv::vision
