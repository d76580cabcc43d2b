#include "vision/synth/synth_sequence.h"

#include <algorithm>
#include <cmath>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::vision {
namespace {

Eigen::Vector3f Srgb(int r, int g, int b) { return AlbedoFromSrgb(r, g, b); }

// A uniformly random rotation (for the ball's pattern).
Eigen::Matrix3d RandomRotation(Rng& rng) {
  Eigen::Quaterniond q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
  if (q.norm() < 1e-9) q = Eigen::Quaterniond::Identity();
  return q.normalized().toRotationMatrix();
}

// A robot's colours and proportions under variety: black to dark grey bodies for a share of them.
void VaryRobot(Rng& r, const SceneVariety& v, RobotLook& look) {
  if (r.Chance(v.dark_robot_share)) {
    const int body = r.UniformInt(14, 70), limb = r.UniformInt(10, 45);
    look.body_albedo = Srgb(body, body, body + 2);
    look.limb_albedo = Srgb(limb, limb, limb);
  }
  look.height_scale = r.Uniform(v.height_scale_min, v.height_scale_max);
  look.width_scale = r.Uniform(v.width_scale_min, v.width_scale_max);
  const double feet = r.Uniform(v.foot_scale_min, v.foot_scale_max);
  look.foot_half_size = Eigen::Vector3d(0.1 * feet, 0.05 * feet, 0.02);
}

struct Placement {
  std::vector<std::pair<Eigen::Vector2d, double>> taken;  // centre, clearance radius
  bool Free(const Eigen::Vector2d& p, double r) const {
    for (const auto& [c, cr] : taken)
      if ((p - c).norm() < r + cr) return false;
    return true;
  }
};

// A field point at bearing/distance from the robot (ego bearing), or uniformly on the field.
Eigen::Vector2d Around(Rng& rng, const FieldPose& robot, double bearing, double spread, double d_min, double d_max) {
  const double b = robot.theta_rad + bearing + rng.Uniform(-spread, spread);
  const double d = rng.Uniform(d_min, d_max);
  return {robot.x_m + d * std::cos(b), robot.y_m + d * std::sin(b)};
}

}  // namespace

Scene GenerateScene(const FieldDimensions& field, Rng& rng, const FieldPose& robot, double look,
                    const SceneVariety& variety) {
  Scene s = MakeFieldScene(field);
  Rng vrng(variety.seed);
  const double hx = field.length_m / 2, hy = field.width_m / 2;
  const double cx = hx + field.border_strip_m, cy = hy + field.border_strip_m;  // carpet
  Placement place;
  place.taken.push_back({{robot.x_m, robot.y_m}, 0.3});
  for (const SceneGoalPost& g : s.goal_posts) place.taken.push_back({g.base_in_field, 0.12});

  // Other robots (before the balls: they are bigger).
  const int n_robots = rng.UniformInt(2, 4);
  const bool team_cyan = rng.Chance(0.5);
  for (int i = 0; i < n_robots; ++i) {
    const bool in_view = rng.Chance(0.5);
    for (int attempt = 0; attempt < 30; ++attempt) {
      const Eigen::Vector2d p = in_view ? Around(rng, robot, look, 0.9, 0.8, 4.0)
                                        : Eigen::Vector2d(rng.Uniform(-hx, hx), rng.Uniform(-hy, hy));
      const double yaw = rng.Uniform(-M_PI, M_PI);
      if (std::abs(p.x()) > hx + 0.3 || std::abs(p.y()) > hy + 0.3 || !place.Free(p, 0.3)) continue;
      RobotLook look_r;
      const double body = rng.Uniform(0.0, 1.0);
      look_r.body_albedo = body < 0.6 ? Srgb(232, 232, 230) : Srgb(196, 198, 200);
      look_r.limb_albedo = rng.Chance(0.5) ? Srgb(150, 150, 155) : Srgb(210, 210, 210);
      look_r.marker_albedo = (i % 2 == 0) == team_cyan ? Srgb(20, 170, 220) : Srgb(210, 40, 150);
      look_r.stride_m = rng.Uniform(-0.06, 0.06);
      look_r.arm_swing_rad = rng.Uniform(-0.25, 0.25);
      if (variety.enabled) VaryRobot(vrng, variety, look_r);
      AddRobot(s, {p.x(), p.y(), yaw}, look_r);
      place.taken.push_back({p, 0.3});
      break;
    }
  }

  // Balls: usually one, sometimes two or three.
  const double u = rng.Uniform();
  const int n_balls = u < 0.75 ? 1 : (u < 0.93 ? 2 : 3);
  for (int i = 0; i < n_balls; ++i) {
    const bool in_view = rng.Chance(0.65);
    for (int attempt = 0; attempt < 30; ++attempt) {
      const Eigen::Vector2d p =
          in_view ? Around(rng, robot, look, 0.75, 0.35, 4.8)
                  : Eigen::Vector2d(rng.Uniform(-hx - 0.5, hx + 0.5), rng.Uniform(-hy - 0.5, hy + 0.5));
      if (std::abs(p.x()) > cx - 0.15 || std::abs(p.y()) > cy - 0.15 || !place.Free(p, 0.12)) continue;
      BallLook look_b;
      look_b.radius_m = 0.1;
      look_b.orientation = RandomRotation(rng);
      const double colour = rng.Uniform();
      look_b.patch_albedo = colour < 0.7 ? Srgb(25, 25, 28) : (colour < 0.85 ? Srgb(30, 60, 170) : Srgb(190, 30, 35));
      look_b.patch_radius_rad = rng.Uniform(0.26, 0.33);
      AddBall(s, p, look_b);
      place.taken.push_back({p, 0.12});
      break;
    }
  }

  // Beyond the carpet: people and white clutter, between the carpet and the walls.
  auto outside_with = [&](Rng& r, double margin_min, double margin_max) {
    const int side = r.UniformInt(0, 3);
    const double m = r.Uniform(margin_min, margin_max);
    if (side < 2) return Eigen::Vector2d(r.Uniform(-cx - 1.0, cx + 1.0), (side == 0 ? 1 : -1) * (cy + m));
    return Eigen::Vector2d((side == 2 ? 1 : -1) * (cx + m), r.Uniform(-cy - 1.0, cy + 1.0));
  };
  auto outside = [&](double margin_min, double margin_max) { return outside_with(rng, margin_min, margin_max); };
  const std::array<Eigen::Vector3f, 8> shirts{Srgb(40, 60, 140),  Srgb(230, 230, 228), Srgb(160, 30, 35),
                                              Srgb(40, 40, 42),   Srgb(90, 90, 95),    Srgb(220, 180, 60),
                                              Srgb(120, 80, 160), Srgb(50, 120, 70)};
  const std::array<Eigen::Vector3f, 4> trousers{Srgb(35, 40, 60), Srgb(30, 30, 32), Srgb(110, 100, 80),
                                                Srgb(80, 80, 85)};
  const int n_people = rng.UniformInt(4, 10);
  for (int i = 0; i < n_people; ++i) {
    const Eigen::Vector2d p = outside(0.25, 2.5);
    const double yaw = std::atan2(-p.y(), -p.x()) + rng.Uniform(-0.6, 0.6);
    const double height = rng.Uniform(1.55, 1.9);
    AddPerson(s, p, yaw, height, shirts[static_cast<size_t>(rng.UniformInt(0, 7))],
              trousers[static_cast<size_t>(rng.UniformInt(0, 3))]);
  }
  const int n_clutter = rng.UniformInt(3, 7);
  for (int i = 0; i < n_clutter; ++i) {
    const Eigen::Vector2d p = outside(0.3, 2.6);
    const double yaw = std::atan2(-p.y(), -p.x()) + M_PI / 2 + rng.Uniform(-0.3, 0.3);
    const int kind = rng.UniformInt(0, 2);
    const int w = rng.UniformInt(228, 245);
    const Eigen::Vector3f white = Srgb(w, w, w - 4);
    if (kind == 0) {  // a board, on the floor or on two legs
      const double len = rng.Uniform(1.0, 2.0), height = rng.Uniform(0.6, 1.0),
                   lift = rng.Chance(0.5) ? rng.Uniform(0.2, 0.5) : 0.0;
      AddBox(s, p, yaw, {len, 0.04, height}, white, lift);
      if (lift > 0)
        for (const double end : {-0.4, 0.4}) {
          const Eigen::Vector2d leg = p + end * len * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
          AddBox(s, leg, yaw, {0.04, 0.04, lift}, Srgb(90, 90, 95));
        }
    } else if (kind == 1) {
      const double e = rng.Uniform(0.3, 0.7);
      AddBox(s, p, yaw + rng.Uniform(-0.5, 0.5), {e, e * rng.Uniform(0.7, 1.2), e * rng.Uniform(0.6, 1.0)},
             white);  // crate
    } else {
      AddBox(s, p, yaw, {rng.Uniform(1.5, 2.0), 0.7, 0.75}, white);  // table with a cloth
    }
  }
  if (!variety.enabled) return s;

  // Variety: more people in shirts of any colour, white trusses and standing boards.
  const int n_extra = vrng.UniformInt(variety.extra_people_min, variety.extra_people_max);
  for (int i = 0; i < n_extra; ++i) {
    const Eigen::Vector2d p = outside_with(vrng, 0.25, 2.6);
    const double yaw = std::atan2(-p.y(), -p.x()) + vrng.Uniform(-0.8, 0.8);
    const double height = vrng.Uniform(1.5, 1.95);
    const Eigen::Vector3f shirt = Srgb(vrng.UniformInt(15, 245), vrng.UniformInt(15, 245), vrng.UniformInt(15, 245));
    const int t = vrng.UniformInt(20, 140);
    AddPerson(s, p, yaw, height, shirt, Srgb(t, t, vrng.UniformInt(20, 140)));
  }
  const int n_white = vrng.UniformInt(variety.white_things_min, variety.white_things_max);
  for (int i = 0; i < n_white; ++i) {
    const Eigen::Vector2d p = outside_with(vrng, 0.3, 2.6);
    const double yaw = std::atan2(-p.y(), -p.x()) + M_PI / 2 + vrng.Uniform(-0.3, 0.3);
    const int w = vrng.UniformInt(225, 250);
    const Eigen::Vector3f white = Srgb(w, w, w - 3);
    if (vrng.Chance(0.5)) {  // a truss: a thin white column, 1.8..3 m
      const double side = vrng.Uniform(0.06, 0.14);
      AddBox(s, p, yaw, {side, side, vrng.Uniform(1.8, 3.0)}, white);
    } else {  // a standing board
      AddBox(s, p, yaw, {vrng.Uniform(0.8, 2.5), 0.03, vrng.Uniform(1.2, 2.2)}, white);
    }
  }
  return s;
}

bool SynthSequenceOptions::Check(std::string* why) const {
  if (!(frames >= 1 && frames <= 1000000)) return CheckFail(why, "frames: must be in [1, 1000000]");
  if (lightings.empty() || lightings.size() > 4) return CheckFail(why, "lightings: give 1 to 4 conditions");
  for (size_t i = 0; i < lightings.size(); ++i)
    for (size_t j = i + 1; j < lightings.size(); ++j)
      if (lightings[i] == lightings[j])
        return CheckFail(why, std::string("lightings: ") + ToString(lightings[i]) + " given twice");
  if (!(frame_step_s > 0 && frame_step_s <= 10)) return CheckFail(why, "frame_step_s: must be in (0, 10]");
  if (!(segment_frames >= 1 && segment_frames <= 10000)) return CheckFail(why, "segment_frames: must be in [1, 10000]");
  std::string w;
  if (!field.Check(&w)) return CheckFail(why, "field." + w);
  if (!robot.Check(&w)) return CheckFail(why, "robot." + w);
  return true;
}

struct SynthSequence::Segment {
  FieldPose start;
  double v = 0, vy = 0, omega = 0;  // walking twist, ego frame: m/s, m/s, rad/s
  bool walking = false;
  double yaw0 = 0, yaw_amp = 0, yaw_freq = 0, yaw_phase = 0;
  double pitch0 = 0, pitch_amp = 0, pitch_freq = 0, pitch_phase = 0;
  double step_freq = 1.8, step_phase = 0, lean = 0;
  std::shared_ptr<const Scene> scene;
  Rng light_rng{0};  // copied per frame: DrawIllumination draws the same count for every condition
  Eigen::Vector2d look_at{0, 0};
  SegmentLook look;  // variety (defaults with kNone)
  int64_t carpet_block = 0;
  CarpetLook carpet;
};

SynthSequence::SynthSequence(SynthSequenceOptions options) : options_(std::move(options)) {
  std::string why;
  SV_REQUIRE(options_.Check(&why), why);
}

Lighting SynthSequence::LightingOf(int64_t index) const {
  const int64_t n = static_cast<int64_t>(options_.lightings.size());
  const int64_t block = std::clamp<int64_t>(index * n / options_.frames, 0, n - 1);
  return options_.lightings[static_cast<size_t>(block)];
}

std::vector<Lighting> SynthSequence::LightingsPresent() const {
  std::vector<Lighting> out;
  for (int64_t i = 0; i < options_.frames; ++i) {
    const Lighting l = LightingOf(i);
    if (out.empty() || out.back() != l) out.push_back(l);
  }
  return out;
}

std::shared_ptr<const SynthSequence::Segment> SynthSequence::SegmentAt(int64_t k) {
  if (cached_ && cached_index_ == k) return cached_;
  auto seg = std::make_shared<Segment>();
  Rng rng(HashCombine(options_.seed, static_cast<uint64_t>(k)));
  const FieldDimensions& f = options_.field;
  const double hx = f.length_m / 2, hy = f.width_m / 2;
  seg->start.x_m = rng.Uniform(-hx + 0.4, hx - 0.4);
  seg->start.y_m = rng.Uniform(-hy + 0.3, hy - 0.3);
  if (rng.Chance(0.5)) {
    const double goal_x = rng.Chance(0.5) ? hx : -hx;
    seg->start.theta_rad = std::atan2(-seg->start.y_m, goal_x - seg->start.x_m) + rng.Uniform(-0.8, 0.8);
  } else {
    seg->start.theta_rad = rng.Uniform(-M_PI, M_PI);
  }
  seg->walking = rng.Chance(0.65);
  seg->v = seg->walking ? rng.Uniform(0.05, 0.25) : 0.0;
  seg->vy = seg->walking ? rng.Uniform(-0.05, 0.05) : 0.0;
  seg->omega = seg->walking ? rng.Uniform(-0.4, 0.4) : 0.0;
  seg->yaw0 = rng.Uniform(-1.0, 1.0);
  seg->yaw_amp = rng.Uniform(0.1, 0.5);
  seg->yaw_freq = rng.Uniform(0.2, 0.7);
  seg->yaw_phase = rng.Uniform(0, 2 * M_PI);
  seg->pitch0 = rng.Uniform(0.25, 0.85);
  const bool vary = options_.variety != Variety::kNone;
  if (vary) {
    seg->look = DrawSegmentLook(options_.variety, options_.seed, k);
    seg->pitch0 = seg->look.pitch_min_rad + (seg->look.pitch_max_rad - seg->look.pitch_min_rad) * (seg->pitch0 - 0.25) / 0.6;
    seg->carpet_block = k / kCarpetBlockSegments;
  }
  seg->carpet = DrawCarpetLook(options_.variety, options_.seed, seg->carpet_block, f);
  seg->pitch_amp = rng.Uniform(0.03, 0.15);
  seg->pitch_freq = rng.Uniform(0.2, 0.6);
  seg->pitch_phase = rng.Uniform(0, 2 * M_PI);
  seg->step_freq = rng.Uniform(1.6, 2.2);
  seg->step_phase = rng.Uniform(0, 2 * M_PI);
  seg->lean = seg->walking ? rng.Uniform(0.03, 0.08) : rng.Uniform(0.0, 0.03);
  const double look_distance = 0.75 / std::tan(std::clamp(seg->pitch0, 0.2, 1.2)) + 0.5;
  const double b = seg->start.theta_rad + seg->yaw0;
  seg->look_at =
      Eigen::Vector2d(seg->start.x_m + look_distance * std::cos(b), seg->start.y_m + look_distance * std::sin(b));
  FieldDimensions scene_field = f;
  scene_field.line_width_m = seg->carpet.line_width_m;
  seg->scene = std::make_shared<const Scene>(GenerateScene(scene_field, rng, seg->start, seg->yaw0, seg->look.scene));
  seg->light_rng = rng;
  cached_index_ = k;
  cached_ = seg;
  return seg;
}

SynthFrameSpec SynthSequence::Frame(int64_t index) {
  SV_REQUIRE(index >= 0 && index < options_.frames, "frame index out of range");
  const int64_t k = index / options_.segment_frames;
  const std::shared_ptr<const Segment> seg = SegmentAt(k);
  const double tau = static_cast<double>(index - k * options_.segment_frames) * options_.frame_step_s;
  SynthFrameSpec s;
  s.index = index;
  s.stamp_s = static_cast<double>(index) * options_.frame_step_s;
  s.lighting = LightingOf(index);
  s.motion_blur = options_.motion_blur;
  s.scene = seg->scene;

  // The walking twist integrated in closed form (constant v, vy, omega).
  const double th0 = seg->start.theta_rad, wt = seg->omega * tau;
  double dx, dy;
  if (std::abs(seg->omega) < 1e-9) {
    dx = seg->v * tau;
    dy = seg->vy * tau;
  } else {
    dx = (seg->v * std::sin(wt) + seg->vy * (std::cos(wt) - 1.0)) / seg->omega;
    dy = (seg->v * (1.0 - std::cos(wt)) + seg->vy * std::sin(wt)) / seg->omega;
  }
  s.robot_pose.x_m = seg->start.x_m + std::cos(th0) * dx - std::sin(th0) * dy;
  s.robot_pose.y_m = seg->start.y_m + std::sin(th0) * dx + std::cos(th0) * dy;
  s.robot_pose.theta_rad = std::remainder(th0 + wt, 2 * M_PI);

  KinematicState& ks = s.kinematics;
  const double step = 2 * M_PI * seg->step_freq * tau + seg->step_phase;
  const double sway = seg->walking ? 1.0 : 0.12;
  ks.torso_roll_rad = sway * 0.035 * std::sin(step);
  ks.torso_pitch_rad = seg->lean + sway * 0.015 * std::sin(2 * step);
  ks.torso_height_m = options_.robot.torso_height_m - (seg->walking ? 0.01 + 0.004 * std::cos(2 * step) : 0.0);
  if (options_.variety != Variety::kNone) ks.torso_height_m += seg->look.torso_height_offset_m;
  const double yaw_limit = std::min(1.2, options_.robot.head_yaw_limit_rad);
  ks.head_yaw_rad = std::clamp(seg->yaw0 + seg->yaw_amp * std::sin(2 * M_PI * seg->yaw_freq * tau + seg->yaw_phase),
                               -yaw_limit, yaw_limit);
  ks.head_pitch_rad =
      std::clamp(seg->pitch0 + seg->pitch_amp * std::sin(2 * M_PI * seg->pitch_freq * tau + seg->pitch_phase),
                 std::max(0.1, options_.robot.head_pitch_min_rad), std::min(1.0, options_.robot.head_pitch_max_rad));
  s.ego_from_torso = EgoFromTorso(ks.torso_roll_rad, ks.torso_pitch_rad, ks.torso_height_m);
  s.ego_from_camera = EgoFromCamera(options_.robot, ks, options_.offset);
  s.field_from_camera = s.robot_pose.FieldFromEgo3d() * s.ego_from_camera;
  RobotLook own;
  own.stride_m = seg->walking ? 0.05 * std::sin(step) : 0.0;
  s.own_body = MakeOwnBody(s.robot_pose, own);

  Rng light = seg->light_rng;
  s.illumination = DrawIllumination(s.lighting, light, {seg->start.x_m, seg->start.y_m}, seg->look_at, options_.field);
  if (options_.variety != Variety::kNone) seg->look.light.ApplyTo(s.illumination);
  s.carpet_block = seg->carpet_block;
  s.carpet = seg->carpet;
  Rng frame_rng(HashCombine(options_.seed ^ 0xF4A3E5ULL, static_cast<uint64_t>(index)));
  s.illumination.noise_seed = frame_rng.Next();
  double blur_len = frame_rng.Uniform(2.5, 7.0);
  const double blur_angle = frame_rng.Uniform(0, M_PI);
  if (options_.variety != Variety::kNone)  // the same draw, mapped onto the look's range
    blur_len = seg->look.blur_min_px + (seg->look.blur_max_px - seg->look.blur_min_px) * (blur_len - 2.5) / 4.5;
  if (options_.motion_blur) {
    s.illumination.motion_blur_px = static_cast<float>(blur_len);
    s.illumination.motion_blur_angle_rad = static_cast<float>(blur_angle);
  }
  return s;
}

}  // namespace sv::vision
