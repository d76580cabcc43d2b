#include "vision/detectors/obstacle_detector.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/connected_components.h"

namespace sv::vision {

bool ObstacleOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) { if (why) *why = m; return false; };
  if (min_area_px < 1) return fail("min_area_px: must be >= 1");
  if (!(min_distance_m >= 0)) return fail("min_distance_m: must be >= 0");
  if (!(max_distance_m > min_distance_m)) return fail("max_distance_m: must be > min_distance_m");
  if (!(cluster_distance_m >= 0)) return fail("cluster_distance_m: must be >= 0");
  if (touching_feet_px < -1) return fail("touching_feet_px: must be >= -1");
  if (open_px < 0 || open_px > 15) return fail("open_px: must be in [0, 15]");
  if (!(darkness_ratio > 0 && darkness_ratio <= 1)) return fail("darkness_ratio: must be in (0, 1]");
  if (surround_min_px < 1) return fail("surround_min_px: must be >= 1");
  if (!(max_white_surround > 0 && max_white_surround <= 1)) return fail("max_white_surround: must be in (0, 1]");
  if (!(max_width_m > 0)) return fail("max_width_m: must be > 0");
  if (!(min_green_below >= 0 && min_green_below <= 1)) return fail("min_green_below: must be in [0, 1]");
  if (!(post_min_height_m >= 0 && post_min_height_m <= 5)) return fail("post_min_height_m: must be in [0, 5]");
  if (!(post_max_width_m >= 0 && post_max_width_m <= 1)) return fail("post_max_width_m: must be in [0, 1]");
  if (!(standing_low_m > 0 && standing_low_m <= standing_high_m)) return fail("standing_low_m: must be in (0, standing_high_m]");
  if (!(shadow_ratio >= 0 && shadow_ratio < 1)) return fail("shadow_ratio: must be in [0, 1)");
  if (!(solid_ratio >= 0 && solid_ratio <= shadow_ratio)) return fail("solid_ratio: must be in [0, shadow_ratio]");
  if (!(dark_hall_share >= 0 && dark_hall_share <= 1)) return fail("dark_hall_share: must be in [0, 1]");
  if (dark_hall_v < 1 || dark_hall_v > 255) return fail("dark_hall_v: must be in [1, 255]");
  if (!(ball_diameter_m >= 0 && ball_diameter_m < standing_low_m)) return fail("ball_diameter_m: must be in [0, standing_low_m)");
  if (!(min_standing_fraction >= 0 && min_standing_fraction <= 1)) return fail("min_standing_fraction: must be in [0, 1]");
  std::string w;
  if (!body.Check(&w)) {
    if (why) *why = "body." + w;
    return false;
  }
  return true;
}

namespace {

// The pixels of component `label` at least `floor_v` bright in `value` (the component's frame);
// when `solid`, less those within 2 px of the component's pixels below half of floor_v (a
// shadow's rim) and opened with a 3x3 square: their box, their count, and the lowest row with two or
// more of them (its column sum and count). Box and row are in the frame of `labels`.
struct LitPixels {
  cv::Rect box;
  int pixels = 0;
  int bottom_row = -1;
  double bottom_sum = 0;
  int bottom_count = 0;
};
std::optional<LitPixels> LitPart(const cv::Mat& labels, int label, const cv::Rect& local, const cv::Mat& value, double floor_v,
                                 bool solid) {
  const cv::Mat mine = labels(local) == label;
  cv::Mat lit = mine & (value(local) >= floor_v);
  if (solid) {
    cv::Mat deep = mine & (value(local) < 0.5 * floor_v);
    cv::dilate(deep, deep, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    lit.setTo(0, deep);
    cv::morphologyEx(lit, lit, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}), {-1, -1}, 1, cv::BORDER_REPLICATE);
  }
  LitPixels out;
  int x0 = local.width, x1 = -1, y0 = local.height, y1 = -1;
  for (int v = local.height - 1; v >= 0; --v) {
    const uint8_t* row = lit.ptr<uint8_t>(v);
    double row_sum = 0;
    int row_count = 0;
    for (int u = 0; u < local.width; ++u)
      if (row[u]) {
        row_sum += u;
        ++row_count;
        x0 = std::min(x0, u);
        x1 = std::max(x1, u);
      }
    if (row_count == 0) continue;
    out.pixels += row_count;
    y0 = v;
    y1 = std::max(y1, v);
    if (out.bottom_count == 0 && row_count >= 2) {
      out.bottom_row = v + local.y;
      out.bottom_sum = row_sum + static_cast<double>(row_count) * local.x;
      out.bottom_count = row_count;
    }
  }
  if (out.bottom_count == 0) return std::nullopt;
  out.box = cv::Rect(x0 + local.x, y0 + local.y, x1 - x0 + 1, y1 - y0 + 1);
  return out;
}

// The widest span (first to last pixel) of component `label` in the lowest `rows` rows of `box`
// (image pixels; `labels` covers the image from `origin`).
int WidestLowSpan(const cv::Mat& labels, int label, const cv::Point& origin, const cv::Rect& box, int rows) {
  int widest = 0;
  for (int v = box.y + box.height - 1; v >= std::max(box.y, box.y + box.height - rows); --v) {
    const int* row = labels.ptr<int>(v - origin.y);
    int first = -1, last = -1;
    for (int u = box.x; u < box.x + box.width; ++u)
      if (row[u - origin.x] == label) {
        if (first < 0) first = u;
        last = u;
      }
    if (first >= 0) widest = std::max(widest, last - first + 1);
  }
  return widest;
}

// The share of the row span +-half_px around the image of the point `height_m` straight above
// `ground` whose pixels pass `test(row, column)`; nullopt when that point is not in the image.
template <typename PixelTest>
std::optional<double> ShareAbove(const FrameContext& ctx, const Eigen::Vector2d& ground, double height_m, int half_px,
                                 const PixelTest& test) {
  const auto up = ctx.projection.EgoToPixel({ground.x(), ground.y(), height_m});
  if (!up) return std::nullopt;
  const int u = static_cast<int>(std::lround(up->x())), v = static_cast<int>(std::lround(up->y()));
  const cv::Size size = ctx.green_mask.size();
  if (v < 0 || v >= size.height || u < 0 || u >= size.width) return std::nullopt;
  int span = 0, count = 0;
  for (int x = std::max(0, u - half_px); x <= std::min(size.width - 1, u + half_px); ++x) {
    ++span;
    count += test(v, x);
  }
  return static_cast<double>(count) / span;
}

// Five points standing_low_m..standing_high_m above `ground`, projected into the image: does at
// least min_standing_fraction of those in view show a body? Each looks at a row span of
// +-half_px (between two legs the grass shows through) and needs 30 % body pixels: neither grass
// nor black (black counts inside the field: a dark leg, not the unlit floor beyond it).
bool SomethingStandsOn(const FrameContext& ctx, const Eigen::Vector2d& ground, int half_px, const ObstacleOptions& o) {
  auto body = [&](int v, int u) {
    return ctx.green_mask.at<uint8_t>(v, u) == 0 && (ctx.black_mask.at<uint8_t>(v, u) == 0 || ctx.field_mask.at<uint8_t>(v, u) != 0);
  };
  int seen = 0, standing = 0;
  for (int k = 0; k < 5; ++k) {
    const double h = o.standing_low_m + (o.standing_high_m - o.standing_low_m) * k / 4.0;
    const auto share = ShareAbove(ctx, ground, h, half_px, body);
    if (!share) continue;
    ++seen;
    standing += *share >= 0.3;
  }
  return seen == 0 || standing >= o.min_standing_fraction * seen;
}

// A ball on it: white at half the ball's height above `ground` and no longer white at one and a
// half times it (a white leg goes on up; a ball's shadow or patch is capped by the ball).
bool BallOn(const FrameContext& ctx, const cv::Mat& white_mask, const Eigen::Vector2d& ground, int half_px, double diameter_m) {
  auto white = [&](int v, int u) { return white_mask.at<uint8_t>(v, u) != 0; };
  const auto low = ShareAbove(ctx, ground, 0.5 * diameter_m, half_px, white);
  const auto high = ShareAbove(ctx, ground, 1.5 * diameter_m, half_px, white);
  return low && high && *low >= 0.5 && *high < 0.2;
}

// The bounding box of `box` and the white components of `white` (a window of the image whose
// top-left is `origin`) within 2 px of it; nullopt when there is no such white, or when it reaches
// the window's edge (larger than any ball: a line, a robot, a wall).
std::optional<cv::Rect> WhiteAround(const cv::Mat& white, const cv::Point& origin, const cv::Rect& box) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(white, labels, stats, centroids, 8, CV_32S);
  const cv::Rect near = (cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) - origin) & cv::Rect(0, 0, white.cols, white.rows);
  std::optional<cv::Rect> blob;
  std::vector<bool> seen(n, false);
  for (int v = near.y; v < near.y + near.height; ++v) {
    const int* row = labels.ptr<int>(v);
    for (int u = near.x; u < near.x + near.width; ++u) {
      const int l = row[u];
      if (l == 0 || seen[l]) continue;
      seen[l] = true;
      const cv::Rect r(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP), stats.at<int>(l, cv::CC_STAT_WIDTH),
                       stats.at<int>(l, cv::CC_STAT_HEIGHT));
      if (r.x == 0 || r.y == 0 || r.x + r.width == white.cols || r.y + r.height == white.rows) return std::nullopt;
      blob = blob ? (*blob | (r + origin)) : r + origin;
    }
  }
  if (blob) *blob |= box;
  return blob;
}

// A white ball's shaded side: unsaturated (grass: S 150 and more) and brighter than the grass.
constexpr int kPaleMaxSaturation = 60;
constexpr double kPaleOverGrass = 1.25;  // times the mean V of the grass around

// A ball's dark patch (on its rim, or with another patch above it, where BallOn sees no white):
// the component is at most half a ball across, and the white within 2 px of it, with it, fills a
// box about as tall as the silhouette of a ball standing at the component's lowest row ([0.6, 1.5]
// of it) and about as wide ([0.6, 1.6]), reaching past the component by 0.4 of a ball across and
// up and down. The white is taken as it is and, when that reaches too
// far, opened 3x3 (a net's thin mesh behind the ball joins it to the rest of the image; in dim
// light the ball's own white is too speckled to survive the opening). A foot's white is the
// robot's leg and body, which reaches far higher, or there is none (dark legs). When neither
// white has a ball's shape, the white with the ball's grey shade (below) is judged the same way.
bool PatchOfABall(const FrameContext& ctx, const cv::Mat& white_mask, const cv::Rect& box, double diameter_m) {
  const auto g = ctx.projection.PixelToGround({box.x + 0.5 * box.width, box.y + box.height - 1.0}, 50.0);
  if (!g) return false;
  // The silhouette's diameter, across the view ray through the ball's centre (seen from close
  // above, a vertical diameter is foreshortened, the silhouette is not).
  const Eigen::Vector3d centre(g->x(), g->y(), 0.5 * diameter_m);
  const Eigen::Vector3d ray = centre - ctx.projection.camera_position_in_ego();
  const Eigen::Vector3d side = ray.cross(Eigen::Vector3d::UnitZ());
  if (side.norm() < 1e-9) return false;  // straight below the camera: inside the own body's mask
  const Eigen::Vector3d across = side.normalized() * (0.5 * diameter_m);
  const auto left = ctx.projection.EgoToPixel(centre + across), right = ctx.projection.EgoToPixel(centre - across);
  if (!left || !right) return false;
  const double ball_px = (*left - *right).norm();
  if (ball_px < 6) return false;  // too small to tell a ball from anything else
  if (box.width > 0.5 * ball_px || box.height > 0.5 * ball_px) return false;  // a foot as large as a ball
  const int reach = static_cast<int>(std::ceil(1.5 * ball_px));
  const cv::Rect window =
      cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) & cv::Rect(0, 0, white_mask.cols, white_mask.rows);
  auto ball_shaped = [&](const std::optional<cv::Rect>& blob) {
    if (!blob) return false;
    const double height_ratio = blob->height / ball_px, aspect = static_cast<double>(blob->width) / blob->height;
    // The patch lies inside the ball's silhouette, so the ball extends past it by at least the
    // rest of its width across and of its height up and down (half a ball, as a patch is at most
    // half): a foot's leg rises from it and is hardly wider.
    const double past_across = blob->width - box.width, past_along = blob->height - box.height;
    return height_ratio >= 0.6 && height_ratio <= 1.5 && aspect >= 0.6 && aspect <= 1.6 && past_across >= 0.4 * ball_px &&
           past_along >= 0.4 * ball_px;
  };
  const auto raw = WhiteAround(white_mask(window), window.tl(), box);
  if (ball_shaped(raw)) return true;
  if (raw) return false;  // the white stayed near: it just has no ball's shape
  cv::Mat opened;
  cv::morphologyEx(white_mask(window), opened, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  if (ball_shaped(WhiteAround(opened, window.tl(), box))) return true;
  // With the light from one side the white range holds only the ball's lit part; its shaded part
  // is grey: unsaturated, and brighter than the grass around. That, opened by a sixth of a ball
  // (a painted line behind the ball joins it to the rest of the image), is the ball.
  const cv::Mat green = ctx.green_mask(window);
  if (cv::countNonZero(green) == 0) return false;
  const double grass_v = cv::mean(ctx.planes[2](window), green)[0];
  cv::Mat pale = (ctx.planes[1](window) <= kPaleMaxSaturation) & (ctx.planes[2](window) >= kPaleOverGrass * grass_v);
  pale |= white_mask(window);
  const int k = std::max(3, static_cast<int>(ball_px / 6) | 1);
  cv::morphologyEx(pale, pale, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
  return ball_shaped(WhiteAround(pale, window.tl(), box));
}

// The share of the pixels that are not grass (every 4th row and column) darker than V dark_v.
double UnlitShare(const FrameContext& ctx, int dark_v) {
  int unlit = 0, other = 0;
  for (int v = 0; v < ctx.green_mask.rows; v += 4) {
    const uint8_t* green = ctx.green_mask.ptr<uint8_t>(v);
    const uint8_t* value = ctx.planes[2].ptr<uint8_t>(v);
    for (int u = 0; u < ctx.green_mask.cols; u += 4) {
      if (green[u]) continue;
      ++other;
      unlit += value[u] < dark_v;
    }
  }
  return other > 0 ? static_cast<double>(unlit) / other : 0.0;
}

// Two boxes closer than gap_px in the image, sideways and up or down.
bool Touching(const cv::Rect& a, const cv::Rect& b, int gap_px) {
  const cv::Rect grown(a.x - gap_px, a.y - gap_px, a.width + 2 * gap_px, a.height + 2 * gap_px);
  return (grown & b).area() > 0;
}

}  // namespace

ObstacleResult DetectObstacles(const FrameContext& ctx, const ObstacleOptions& o) {
  ObstacleResult out;
  if (ctx.field_mask.empty()) return out;
  // Obstacles stand inside the field: work in its bounding box.
  const cv::Rect image(0, 0, ctx.field_mask.cols, ctx.field_mask.rows);
  const cv::Rect roi = ctx.field_polygon.empty() ? image : cv::boundingRect(ctx.field_polygon) & image;
  if (roi.area() == 0) return out;
  // Without a pose (a foreign image) the ground is unknown: the rules in metres are skipped, feet
  // are one robot only where they touch in the image, and a foot's ego position is left at 0.
  const bool posed = ctx.frame.has_pose;
  out.body_mask = posed ? BodyMask(ctx.projection, o.body) : cv::Mat::zeros(ctx.field_mask.size(), CV_8U);
  // White as the goal posts see it: relative to the field in dim light (a ball there is grey).
  const cv::Mat& white_mask = ctx.white_relative_mask.empty() ? ctx.white_mask : ctx.white_relative_mask;
  // The shadow rules only in a dark hall (ObstacleOptions::dark_hall_share).
  if (o.shadow_ratio > 0) {
    out.unlit_share = UnlitShare(ctx, o.dark_hall_v);
    out.dark_hall = out.unlit_share >= o.dark_hall_share;
  }
  const double shadow_ratio = out.dark_hall ? o.shadow_ratio : 0.0;
  const double solid_ratio = out.dark_hall ? o.solid_ratio : 0.0;
  cv::Mat black;
  cv::bitwise_and(ctx.black_mask(roi), ctx.field_mask(roi), black);
  black.setTo(0, out.body_mask(roi));
  if (o.open_px > 0) cv::morphologyEx(black, black, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {o.open_px, o.open_px}));
  cv::Mat labels, stats;
  const int n = ConnectedComponentsWithBoxes(black, labels, stats);
  struct Foot {
    Eigen::Vector2d px, ground;
    cv::Rect box;
    int area;
    bool post_like;  // tall and as thin as a goal post (ObstacleOptions::post_min_height_m)
  };
  std::vector<Foot> feet;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < o.min_area_px) continue;
    const cv::Rect local(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_WIDTH),
                         stats.at<int>(i, cv::CC_STAT_HEIGHT));
    // Lowest point: the mean column of the component's pixels in its bottom row.
    const int row = local.y + local.height - 1;
    const int* lab = labels.ptr<int>(row);
    double sum = 0;
    int count = 0;
    for (int u = local.x; u < local.x + local.width; ++u)
      if (lab[u] == i) { sum += u; ++count; }
    if (count == 0) continue;
    const cv::Rect box = local + roi.tl();
    auto reject = [&](const char* why) { out.rejected.push_back({box, why}); };
    // A dark patch of a ball the ball stage found: its box's centre inside the ball's circle.
    if (o.skip_balls) {
      const Eigen::Vector2d centre(box.x + box.width / 2.0, box.y + box.height / 2.0);
      if (std::any_of(ctx.balls.begin(), ctx.balls.end(),
                      [&](const BallDetection& b) { return (centre - b.center_px).norm() <= b.radius_px; })) {
        reject("a patch of a ball the ball stage found");
        continue;
      }
    }
    // A foot stands on the grass: below its lowest row there is field green (a ball's or a body's
    // dark pattern, or a dark torso above the legs, has something else under it).
    {
      int green_below = 0, below = 0;
      for (int dv = 2; dv <= 6; ++dv) {
        const int v = row + roi.y + dv;
        if (v >= ctx.green_mask.rows) break;
        const uint8_t* g = ctx.green_mask.ptr<uint8_t>(v);
        for (int u = local.x; u < local.x + local.width; ++u)
          if (lab[u] == i) {
            ++below;
            green_below += g[u + roi.x] != 0;
          }
      }
      if (below > 0 && green_below < o.min_green_below * below) {
        reject("no grass under it");
        continue;
      }
    }
    // A foot has grass (or the other foot) to its left and right; a ball's dark patch has the
    // ball, white or shaded grey, there.
    {
      int ground_side = 0, side = 0;
      for (int v = box.y; v < box.y + box.height; ++v) {
        const uint8_t* g = ctx.green_mask.ptr<uint8_t>(v);
        const uint8_t* b = ctx.black_mask.ptr<uint8_t>(v);
        for (const int u : {box.x - 3, box.x + box.width + 2}) {
          if (u < 0 || u >= ctx.green_mask.cols) continue;
          ++side;
          ground_side += (g[u] | b[u]) != 0;
        }
      }
      if (side > 0 && ground_side < 0.3 * side) {
        reject("no grass beside it (a ball's patch)");
        continue;
      }
    }
    // Darker than the lit field around it?
    const int grow = std::max(8, std::max(box.width, box.height) / 2);
    const cv::Rect around = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & image;
    double inside_v = 0, around_v = 0;
    int inside_n = 0, around_n = 0, white_n = 0, ring_n = 0;
    for (int v = around.y; v < around.y + around.height; ++v) {
      const uint8_t* value = ctx.planes[2].ptr<uint8_t>(v);
      const uint8_t* green = ctx.green_mask.ptr<uint8_t>(v);
      const uint8_t* white = white_mask.ptr<uint8_t>(v);
      const bool in_roi_row = v >= roi.y && v < roi.y + roi.height;
      const int* lab_row = in_roi_row ? labels.ptr<int>(v - roi.y) : nullptr;
      for (int u = around.x; u < around.x + around.width; ++u) {
        const bool mine = lab_row && u >= roi.x && u < roi.x + roi.width && lab_row[u - roi.x] == i;
        if (mine) {
          inside_v += value[u];
          ++inside_n;
          continue;
        }
        ++ring_n;
        white_n += white[u] != 0;
        if (green[u]) {
          around_v += value[u];
          ++around_n;
        }
      }
    }
    if (around_n < o.surround_min_px || inside_n == 0) {
      reject("no lit field around it");
      continue;
    }
    const double grass_v = around_v / around_n;  // the lit field around it
    if (inside_v / inside_n > o.darkness_ratio * grass_v) {
      reject("not dark enough against the field around (a shadow?)");
      continue;
    }
    if (white_n > o.max_white_surround * ring_n) {
      reject("inside something white (a ball's or a body's pattern)");
      continue;
    }
    // Black, not unlit: under one hard light a shadow is far darker than a lit black foot. The
    // pixels darker than shadow_ratio of the lit grass around are left out of the foot (its
    // lowest point and box); a component made only of them is a shadow.
    int foot_row = row;
    double foot_sum = sum;
    int foot_count = count;
    cv::Rect foot_box = box;
    if (shadow_ratio > 0) {
      auto lit = LitPart(labels, i, local, ctx.planes[2](roi), shadow_ratio * grass_v, false);
      if (!lit || lit->pixels < o.min_area_px) {
        reject("a shadow (darker than a lit black foot)");
        continue;
      }
      // The lowest point from the solid part, not from a shadow's rim (ObstacleOptions::solid_ratio).
      if (solid_ratio > 0) {
        auto solid = LitPart(labels, i, local, ctx.planes[2](roi), solid_ratio * grass_v, true);
        if (solid && solid->pixels >= o.min_area_px) {
          lit = solid;
        } else if (area >= 4 * o.min_area_px) {
          reject("a shadow (only its rim is as bright as a lit foot)");
          continue;
        }
      }
      foot_row = lit->bottom_row;
      foot_sum = lit->bottom_sum;
      foot_count = lit->bottom_count;
      foot_box = lit->box + roi.tl();
    }
    const Eigen::Vector2d px(foot_sum / foot_count + roi.x, foot_row + roi.y);
    if (!posed) {
      // With no body mask, what reaches the image's bottom edge, or the field's, is the own body or
      // its shadow (or a robot whose feet are below the image): a foot stands on the field.
      // (All of it: 4 px under each of the component's pixels in its lowest row.)
      const int below = row + roi.y + 4;
      bool on_field = below < ctx.field_mask.rows;
      for (int u = local.x; on_field && u < local.x + local.width; ++u)
        if (lab[u] == i && ctx.field_mask.at<uint8_t>(below, u + roi.x) == 0) on_field = false;
      if (!on_field) {
        reject("no field under it (the own body?)");
        continue;
      }
      feet.push_back({px, Eigen::Vector2d::Zero(), foot_box, area, false});
      continue;
    }
    const auto g = ctx.projection.PixelToGround(px, o.max_distance_m + 1.0);
    if (!g) {
      reject("not on the ground");
      continue;
    }
    const double d = g->norm();
    if (d < o.min_distance_m || d > o.max_distance_m) {
      reject("outside the distance interval");
      continue;
    }
    // Something stands on it (a leg above the middle of the feet, not their front edge), and it is
    // not a ball.
    if (o.min_standing_fraction > 0 || o.ball_diameter_m > 0) {
      const auto middle = ctx.projection.PixelToGround({foot_box.x + 0.5 * foot_box.width, foot_box.y + 0.5 * foot_box.height},
                                                       o.max_distance_m + 5.0);
      if (middle && o.min_standing_fraction > 0 && !SomethingStandsOn(ctx, *middle, std::max(2, foot_box.width / 2), o)) {
        reject("nothing stands on it (a ball's patch or a shadow)");
        continue;
      }
      if (middle && o.ball_diameter_m > 0 && BallOn(ctx, white_mask, *middle, std::max(1, foot_box.width / 4), o.ball_diameter_m)) {
        reject("a ball stands on it (its shadow or patches)");
        continue;
      }
      if (o.ball_diameter_m > 0 && PatchOfABall(ctx, white_mask, foot_box, o.ball_diameter_m)) {
        reject("a dark patch of a ball");
        continue;
      }
    }
    // As wide on the ground as a robot's feet at most.
    const auto left = ctx.projection.PixelToGround({foot_box.x, foot_row + roi.y}, o.max_distance_m + 5.0);
    const auto right = ctx.projection.PixelToGround({foot_box.x + foot_box.width - 1, foot_row + roi.y}, o.max_distance_m + 5.0);
    if (!left || !right || (*left - *right).norm() > o.max_width_m) {
      reject("wider than a robot's feet");
      continue;
    }
    // Tall and thin: as wide as its widest span over its lowest sixth (not its box, which the lens
    // widens where it bends a tall bar), at the foot row's metres per pixel.
    bool post_like = false;
    if (o.post_min_height_m > 0 && o.post_max_width_m > 0) {
      const int span = WidestLowSpan(labels, i, roi.tl(), foot_box, std::max(3, foot_box.height / 6));
      const double width_m = (*left - *right).norm() / std::max(1, foot_box.width - 1) * std::max(0, span - 1);
      const auto height = ctx.projection.HeightAbove(*g, {px.x(), static_cast<double>(foot_box.y)});
      post_like = width_m <= o.post_max_width_m && height && *height >= o.post_min_height_m;
    }
    feet.push_back({px, *g, foot_box, area, post_like});
  }
  // A dark torso seen against the far field projects to the ground behind its own robot: a
  // component with another one just below it (sharing its columns, starting within half its height
  // under it) that is nearer on the ground is not the robot's lowest point.
  {
    std::vector<Foot> lowest;
    for (size_t i = 0; i < feet.size(); ++i) {
      const cv::Rect& a = feet[i].box;
      const bool stacked = std::any_of(feet.begin(), feet.end(), [&](const Foot& b) {
        const int overlap = std::min(a.x + a.width, b.box.x + b.box.width) - std::max(a.x, b.box.x);
        const int gap = b.box.y - (a.y + a.height);
        return &b != &feet[i] && overlap > 0.3 * std::min(a.width, b.box.width) && b.box.y + b.box.height > a.y + a.height &&
               gap <= std::max(6, a.height / 2) && (!posed || b.ground.norm() < feet[i].ground.norm());
      });
      if (stacked) {
        out.rejected.push_back({a, "above another dark part of the same robot"});
      } else {
        lowest.push_back(feet[i]);
      }
    }
    feet = std::move(lowest);
  }
  // One robot, two feet: greedy clustering on the ground, or feet that touch in the image (far
  // away a pixel of row moves a foot's ground point by decimetres).
  std::vector<bool> used(feet.size(), false);
  for (size_t i = 0; i < feet.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::vector<size_t> group{i};
    for (size_t j = i + 1; j < feet.size(); ++j) {
      if (used[j]) continue;
      const bool near_on_ground = posed && (feet[j].ground - feet[i].ground).norm() < o.cluster_distance_m;
      const bool touching = o.touching_feet_px >= 0 && Touching(feet[i].box, feet[j].box, o.touching_feet_px);
      if (near_on_ground || touching) {
        used[j] = true;
        group.push_back(j);
      }
    }
    // A lone tall thin dark bar is a goal post in its own shade; a robot dark up to its knees
    // shows two such legs, which make one group.
    if (group.size() == 1 && feet[i].post_like) {
      out.rejected.push_back({feet[i].box, "alone, tall and as thin as a goal post (a post in its own shade)"});
      continue;
    }
    ObstacleDetection ob;
    cv::Rect box = feet[i].box;
    Eigen::Vector2d ground = Eigen::Vector2d::Zero(), px = Eigen::Vector2d::Zero();
    int area = 0;
    for (size_t k : group) {
      ground += feet[k].ground;
      px += feet[k].px;
      box |= feet[k].box;
      area += feet[k].area;
    }
    ob.ego_m = ground / static_cast<double>(group.size());
    ob.foot_px = px / static_cast<double>(group.size());
    // Without the ground, feet joined in the image may stand far apart in depth: the lowest one.
    if (!posed)
      for (size_t k : group)
        if (feet[k].px.y() > ob.foot_px.y()) ob.foot_px = feet[k].px;
    ob.box_px = Eigen::Vector4d(box.x, box.y, box.width, box.height);
    // No equation in the paper: the evidence grows with the black area, saturating at four times
    // the minimum (docs/formats.md).
    ob.probability = std::min(1.0, static_cast<double>(area) / (4.0 * o.min_area_px));
    out.obstacles.push_back(ob);
  }
  return out;
}

}  // namespace sv::vision
