#include "vision/detectors/obstacles/obstacle_measures.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/connected_components.h"

namespace sv::vision::obstacles {

namespace {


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


// The bounding box of `box` and the white components of `white` (a window of the image whose
// top-left is `origin`) within 2 px of it; nullopt when there is no such white, or when it reaches
// the window's edge (larger than any ball: a line, a robot, a wall).
std::optional<cv::Rect> WhiteAround(const cv::Mat& white, const cv::Point& origin, const cv::Rect& box) {
  cv::Mat labels, stats;
  const int n = ConnectedComponentsWithBoxes(white, labels, stats);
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

}  // namespace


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


bool SomethingStandsOn(const FrameContext& ctx, const Eigen::Vector2d& ground, int half_px, const ObstacleGroundRuleOptions& o) {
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

bool BallOn(const FrameContext& ctx, const cv::Mat& white_mask, const Eigen::Vector2d& ground, int half_px, double diameter_m) {
  auto white = [&](int v, int u) { return white_mask.at<uint8_t>(v, u) != 0; };
  const auto low = ShareAbove(ctx, ground, 0.5 * diameter_m, half_px, white);
  const auto high = ShareAbove(ctx, ground, 1.5 * diameter_m, half_px, white);
  return low && high && *low >= 0.5 && *high < 0.2;
}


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

bool Touching(const cv::Rect& a, const cv::Rect& b, int gap_px) {
  const cv::Rect grown(a.x - gap_px, a.y - gap_px, a.width + 2 * gap_px, a.height + 2 * gap_px);
  return (grown & b).area() > 0;
}

}  // namespace sv::vision::obstacles
