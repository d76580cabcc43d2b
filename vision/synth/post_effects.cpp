#include "vision/synth/post_effects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "vision/synth/rng.h"

namespace sv::vision {
namespace {

// 65536 standard normal variates (fixed seed): the sensor noise is drawn from it per frame.
const std::vector<float>& NormalTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    Rng rng(0x5e4503ULL);
    for (float& v : t) v = static_cast<float>(rng.Normal());
    return t;
  }();
  return table;
}


}  // namespace

void SoftenInPlace(cv::Mat& img, double sigma) {
  if (sigma <= 0.0) return;
  const double w = std::exp(-1.0 / (2 * sigma * sigma));
  const int side = static_cast<int>(std::lround(256.0 * w / (1 + 2 * w))), mid = 256 - 2 * side;
  const int rows = img.rows, cols = img.cols;
  cv::Mat tmp(rows, cols, CV_8UC3);
  for (int v = 0; v < rows; ++v) {
    const uint8_t* s = img.ptr<uint8_t>(v);
    uint8_t* d = tmp.ptr<uint8_t>(v);
    for (int u = 0; u < cols; ++u) {
      const int l = std::max(u - 1, 0) * 3, r = std::min(u + 1, cols - 1) * 3, c = u * 3;
      for (int k = 0; k < 3; ++k)
        d[c + k] = static_cast<uint8_t>((side * (s[l + k] + s[r + k]) + mid * s[c + k] + 128) >> 8);
    }
  }
  for (int v = 0; v < rows; ++v) {
    const uint8_t* a = tmp.ptr<uint8_t>(std::max(v - 1, 0));
    const uint8_t* b = tmp.ptr<uint8_t>(v);
    const uint8_t* c = tmp.ptr<uint8_t>(std::min(v + 1, rows - 1));
    uint8_t* d = img.ptr<uint8_t>(v);
    for (int i = 0; i < cols * 3; ++i) d[i] = static_cast<uint8_t>((side * (a[i] + c[i]) + mid * b[i] + 128) >> 8);
  }
}

void MotionBlurInPlace(cv::Mat& img, float length_px, float angle) {
  if (length_px < 1.0f) return;
  const int taps = std::max(2, static_cast<int>(std::ceil(length_px)) + 1);
  const float dx = std::cos(angle), dy = std::sin(angle);
  const int rows = img.rows, cols = img.cols;
  cv::Mat acc(rows, cols, CV_32FC3, cv::Scalar::all(0));
  for (int k = 0; k < taps; ++k) {
    const float s = (static_cast<float>(k) / static_cast<float>(taps - 1) - 0.5f) * length_px;
    const float ox = s * dx, oy = s * dy;
    const int ix = static_cast<int>(std::floor(ox)), iy = static_cast<int>(std::floor(oy));
    const float fx = ox - static_cast<float>(ix), fy = oy - static_cast<float>(iy);
    for (int v = 0; v < rows; ++v) {
      const uint8_t* r0 = img.ptr<uint8_t>(std::clamp(v + iy, 0, rows - 1));
      const uint8_t* r1 = img.ptr<uint8_t>(std::clamp(v + iy + 1, 0, rows - 1));
      float* a = acc.ptr<float>(v);
      for (int u = 0; u < cols; ++u) {
        const int u0 = std::clamp(u + ix, 0, cols - 1) * 3, u1 = std::clamp(u + ix + 1, 0, cols - 1) * 3;
        for (int c = 0; c < 3; ++c) {
          const float top = r0[u0 + c] + fx * (r0[u1 + c] - r0[u0 + c]);
          const float bot = r1[u0 + c] + fx * (r1[u1 + c] - r1[u0 + c]);
          a[3 * u + c] += top + fy * (bot - top);
        }
      }
    }
  }
  const float inv = 1.0f / static_cast<float>(taps);
  for (int v = 0; v < rows; ++v) {
    const float* a = acc.ptr<float>(v);
    uint8_t* d = img.ptr<uint8_t>(v);
    for (int i = 0; i < cols * 3; ++i) d[i] = static_cast<uint8_t>(std::min(255.0f, a[i] * inv + 0.5f));
  }
}

void AddNoiseInPlace(cv::Mat& img, const Illumination& il) {
  const std::vector<float>& normal = NormalTable();
  std::array<float, 256> sigma{};
  for (int v = 0; v < 256; ++v)
    sigma[static_cast<size_t>(v)] = std::sqrt(il.noise_sigma * il.noise_sigma + il.noise_shot * static_cast<float>(v));
  uint64_t state = Mix64(il.noise_seed) | 1u;
  for (int v = 0; v < img.rows; ++v) {
    uint8_t* d = img.ptr<uint8_t>(v);
    for (int u = 0; u < img.cols; ++u) {
      state ^= state >> 12;  // xorshift64*
      state ^= state << 25;
      state ^= state >> 27;
      const uint64_t r = state * 0x2545F4914F6CDD1DULL;
      for (int c = 0; c < 3; ++c) {
        const uint8_t x = d[3 * u + c];
        const float n = normal[(r >> (16 * c)) & 0xffff];
        const float y = static_cast<float>(x) + il.black_level + sigma[x] * n;
        d[3 * u + c] = static_cast<uint8_t>(std::clamp(y + 0.5f, 0.0f, 255.0f));
      }
    }
  }
}


void BlackOutsideImageCircle(cv::Mat& img, const UndistortionLut& lut) {
  for (int v = 0; v < img.rows; ++v) {
    const uint8_t* valid = lut.RowValid(v);
    uint8_t* bgr = img.ptr<uint8_t>(v);
    for (int u = 0; u < img.cols; ++u)
      if (!valid[u]) bgr[3 * u] = bgr[3 * u + 1] = bgr[3 * u + 2] = 0;
  }
}

}  // namespace sv::vision
