#include <gtest/gtest.h>
#include <random>
#include "calibration/camera_difference.h"
#include "calibration/chessboard_renderer.h"
#include "calibration/intrinsic_calibration.h"
#include "vision/camera/camera.h"
namespace sv::calibration {
void Scan(const vision::CameraModel& truth, IntrinsicModel model, const char* label) {
  for (auto [cols, rows, sq] : {std::tuple{9, 6, 0.03}, std::tuple{11, 8, 0.02}}) {
    ChessboardSpec board; board.inner_corners = {cols, rows}; board.square_size_m = sq;
    const ChessboardRenderer renderer(truth, board);
    for (int count : {20}) {
      std::string line;
      double sum = 0;
      for (uint32_t seed : {1u, 2u, 3u, 4u}) {
        auto poses = PlanCalibrationPoses(renderer, count, seed);
        std::mt19937 rng(seed); std::normal_distribution<float> nd(0, 0.085f / 1.4142f);
        std::vector<ChessboardView> views;
        for (size_t i = 0; i < poses.size(); ++i) {
          ChessboardView v{"v", truth.image_size(), {}};
          for (auto& c : renderer.ProjectCorners(poses[i])) v.corners.emplace_back(c->x() + nd(rng), c->y() + nd(rng));
          views.push_back(v);
        }
        IntrinsicOptions o; o.board = board; o.model = model;
        auto r = CalibrateIntrinsics(views, o);
        auto d = CompareCameras(truth, r->camera, 4);
        // best rotation aligning the two cameras' rays (Kabsch)
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        std::vector<std::pair<Eigen::Vector3d, Eigen::Vector2d>> pts;
        for (int v = 0; v < truth.height(); v += 8) for (int u = 0; u < truth.width(); u += 8) {
          auto a = truth.Undistort({u, v}); auto b = r->camera.Undistort({u, v});
          if (!a.ok() || !b.ok()) continue;
          Eigen::Vector3d ra = a.normalized.homogeneous().normalized(), rb = b.normalized.homogeneous().normalized();
          h += ra * rb.transpose(); pts.push_back({ra, Eigen::Vector2d(u, v)});
        }
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d rot = svd.matrixV() * svd.matrixU().transpose();
        double worst = 0;
        for (auto& [ra, px] : pts) { Eigen::Vector3d q = rot * ra; worst = std::max(worst, (r->camera.Distort(q.hnormalized()) - px).norm()); }
        char buf[64]; std::snprintf(buf, sizeof buf, " %.2f/%.2f", d.max_px + (d.skipped ? 100 : 0), worst); line += buf; sum += d.max_px;
      }
      std::printf("%s board %dx%d views %d: max diffs%s\n", label, cols, rows, count, line.c_str());
    }
  }
}
TEST(ZzDebug, Scan) {
  vision::CameraParameters p;
  p.image_size = {320, 240}; p.fx = 210.0; p.fy = 209.3; p.cx = 161.2; p.cy = 118.9;
  p.distortion = {-0.28, 0.09, 0.0004, -0.0003, -0.012};
  Scan(vision::CameraModel(p), IntrinsicModel::kPlumbBob, "plumb320");
  vision::CameraParameters q = vision::DefaultWideAngleCamera().parameters();
  q.fx = 400.0; q.fy = 399.2;
  Scan(vision::CameraModel(q), IntrinsicModel::kRational, "rat117");
}
}
