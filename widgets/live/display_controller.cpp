#include "widgets/live/display_controller.h"

#include <opencv2/imgproc.hpp>

#include "widgets/config/config_document.h"
#include "widgets/core/image_conversion.h"

namespace sv::widgets {
namespace {

// The tint of a class's mask over the image (BGR): one that stands out from the class itself.
cv::Scalar Tint(const std::string& colour_class) {
  if (colour_class == "green") return {255, 0, 255};  // magenta over grass
  if (colour_class == "white" || colour_class == "ball_colour") return {0, 0, 255};  // red over white
  return {0, 255, 255};                               // yellow over black
}

// The camera parameters the undistorted view depends on: DisplayController::undistortions_' key.
std::tuple<int, int, double, double, double, double> UndistortionKey(const vision::CameraModel& m) {
  return {m.width(), m.height(), m.fx(), m.fy(), m.cx(), m.cy()};
}

}  // namespace

DisplayController::DisplayController(LiveController* live, ImageView* view, QObject* parent)
    : QObject(parent), live_(live), view_(view) {
  connect(live_, &LiveController::FrameChanged, this, &DisplayController::Refresh);
}

QString DisplayController::ModeName(ViewMode mode) {
  switch (mode) {
    case ViewMode::kCamera: return tr("Camera image");
    case ViewMode::kUndistorted: return tr("Undistorted");
    case ViewMode::kGreenMask: return tr("Green mask");
    case ViewMode::kWhiteMask: return tr("White mask");
    case ViewMode::kBlackMask: return tr("Black mask");
    case ViewMode::kEdges: return tr("Edge image");
  }
  return {};
}

void DisplayController::SetMode(ViewMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  Refresh();
  emit ModeChanged(mode_);
}

void DisplayController::SetOverlay(const vision::OverlayOptions& options) {
  overlay_ = options;
  Refresh();
  emit OverlayChanged();
}

void DisplayController::SetHighlight(std::optional<std::pair<vision::OverlayLayer, int>> highlight) {
  highlight_ = highlight;
  view_->SetHighlight(highlight_);
}

void DisplayController::SetMaskOverlay(std::optional<MaskOverlay> overlay) {
  const bool class_changed = !overlay || !mask_overlay_ || overlay->colour_class != mask_overlay_->colour_class;
  mask_overlay_ = std::move(overlay);
  if (class_changed) {
    last_mask_.release();
    last_mask_key_.clear();
    added_mask_.release();
    removed_mask_.release();
    added_ = removed_ = 0;
  }
  Refresh();
}

void DisplayController::SetOverlayProvider(const QString& owner, OverlayProvider provider) {
  if (provider) providers_[owner] = std::move(provider);
  else providers_.erase(owner);
  Refresh();
}

const vision::UndistortedView* DisplayController::Undistortion(const LiveFrame& f) {
  if (!f.camera || f.frame.bgr.size() != cv::Size(f.camera->width(), f.camera->height())) return nullptr;
  auto& slot = undistortions_[UndistortionKey(f.camera->model())];
  if (!slot) slot = std::make_unique<vision::UndistortedView>(*f.camera);
  return slot.get();
}

cv::Mat DisplayController::ClassMask(const LiveFrame& f, const std::string& c) const {
  if (c == "green") return f.trace.green_mask;
  if (c == "white") return f.trace.white_mask;
  if (c == "black") return f.trace.black_mask;
  if (c == "ball_colour" && !f.trace.ball_mask.empty()) return f.trace.ball_mask;
  // A class the pipeline did not compute on this frame (the ball stage off or without a field):
  // from the config's range.
  for (const ColourClass& k : ColourClasses()) {
    if (c != k.key || f.frame.bgr.empty()) continue;
    cv::Mat hsv, mask;
    cv::cvtColor(f.frame.bgr, hsv, cv::COLOR_BGR2HSV);
    vision::InRange(hsv, live_->config().*k.range, mask);
    return mask;
  }
  return {};
}

cv::Mat DisplayController::ComposeImage(const LiveFrame& f, QString& missing) {
  cv::Mat base;
  switch (mode_) {
    case ViewMode::kCamera:
    case ViewMode::kUndistorted: base = f.frame.bgr; break;
    case ViewMode::kGreenMask: base = f.trace.green_mask; break;
    case ViewMode::kWhiteMask: base = f.trace.white_mask; break;
    case ViewMode::kBlackMask: base = f.trace.black_mask; break;
    case ViewMode::kEdges:
      base = f.trace.line_edges;
      if (base.empty()) missing = tr("No edge image: the line stage runs only on frames with a camera pose.");
      break;
  }
  if (base.empty()) {
    if (missing.isEmpty()) missing = f.refused.empty() ? tr("Nothing to show for this frame.") : QString::fromStdString(f.refused);
    base = cv::Mat(f.frame.bgr.size(), CV_8UC3, cv::Scalar::all(0));
  }
  cv::Mat shown;
  if (base.channels() == 1) cv::cvtColor(base, shown, cv::COLOR_GRAY2BGR);
  else shown = base.clone();

  // The Colours panel's mask over the image, and what its last change did.
  if (mask_overlay_) {
    const cv::Mat mask = ClassMask(f, mask_overlay_->colour_class);
    if (!mask.empty() && mask.size() == shown.size()) {
      const std::string key = f.frame.name + "#" + std::to_string(f.frame.index) + "/" + mask_overlay_->colour_class;
      if (key == last_mask_key_ && f.config_serial != last_serial_ && !last_mask_.empty()) {
        cv::bitwise_and(mask, ~last_mask_, added_mask_);
        cv::bitwise_and(last_mask_, ~mask, removed_mask_);
        added_ = cv::countNonZero(added_mask_);
        removed_ = cv::countNonZero(removed_mask_);
      } else if (key != last_mask_key_) {
        added_mask_.release();
        removed_mask_.release();
        added_ = removed_ = 0;
      }
      last_mask_ = mask.clone();
      last_mask_key_ = key;
      last_serial_ = f.config_serial;
      const double a = std::clamp(mask_overlay_->opacity, 0.0, 1.0);
      cv::Mat tint(shown.size(), CV_8UC3, Tint(mask_overlay_->colour_class));
      cv::Mat blended;
      cv::addWeighted(shown, 1.0 - a, tint, a, 0.0, blended);
      blended.copyTo(shown, mask);
      if (mask_overlay_->show_changes) {
        if (!added_mask_.empty()) shown.setTo(cv::Scalar(0, 255, 0), added_mask_);
        if (!removed_mask_.empty()) shown.setTo(cv::Scalar(0, 0, 255), removed_mask_);
      }
    }
  }
  if (mode_ == ViewMode::kUndistorted)
    if (const vision::UndistortedView* u = Undistortion(f)) shown = u->Apply(shown);
  return shown;
}

void DisplayController::Refresh() {
  const std::shared_ptr<const LiveFrame> f = live_->current();
  if (!f || f->frame.bgr.empty()) {
    composed_ = QImage();
    view_->SetImage(composed_);
    view_->SetShapes({});
    return;
  }
  // The image is made again only for another frame or view mode, or under (or just after) the
  // Colours panel's mask (which follows the config); a change of shapes alone (an overlay
  // provider's, a toggled layer) keeps it, so the view neither converts nor rescales the same
  // picture again.
  const bool same_image = !composed_.isNull() && !mask_overlay_ && !shown_masked_ && shown_frame_.lock() == f && shown_mode_ == mode_;
  QString missing = same_image ? shown_missing_ : QString();
  cv::Mat shown;
  if (!same_image) shown = ComposeImage(*f, missing);

  std::vector<vision::OverlayShape> shapes;
  if (f->camera) shapes = vision::BuildOverlay(f->detections, vision::Projection(*f->camera, f->frame.ego_from_camera), [&] {
    vision::OverlayOptions o = overlay_;
    o.horizon = o.horizon && f->frame.has_pose;
    o.whole_pixels = mode_ != ViewMode::kUndistorted;  // mapped on below: exact points make smooth curves
    return o;
  }());
  for (const auto& [owner, provider] : providers_) {
    std::vector<vision::OverlayShape> more = provider(*f);
    shapes.insert(shapes.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  if (mode_ == ViewMode::kUndistorted) {
    // The picture was undistorted when it was composed (ComposeImage); the shapes follow it.
    if (const vision::UndistortedView* u = Undistortion(*f)) {
      for (vision::OverlayShape& s : shapes) {
        std::vector<Eigen::Vector2d> mapped;
        for (const auto& p : s.points)
          if (const auto q = u->ToUndistorted(p)) mapped.push_back(*q);
        s.points = std::move(mapped);
      }
    }
  }
  if (!same_image) {
    composed_ = ToQImage(shown);
    shown_frame_ = f;
    shown_mode_ = mode_;
    shown_masked_ = mask_overlay_.has_value();
    shown_missing_ = missing;
  }
  view_->SetPlaceholder(missing);
  view_->SetImage(composed_);
  view_->SetShapes(std::move(shapes));
  view_->SetHighlight(highlight_);
  emit Composed();
}

std::optional<Eigen::Vector2d> DisplayController::ToFramePixel(const QPointF& view_px) const {
  const std::shared_ptr<const LiveFrame> f = live_->current();
  if (!f || f->frame.bgr.empty()) return std::nullopt;
  Eigen::Vector2d p(view_px.x(), view_px.y());
  if (mode_ == ViewMode::kUndistorted && f->camera) {
    const auto it = undistortions_.find(UndistortionKey(f->camera->model()));
    if (it == undistortions_.end() || !it->second) return std::nullopt;
    const auto d = it->second->ToDistorted(p);
    if (!d) return std::nullopt;
    p = *d;
  }
  if (p.x() < -0.5 || p.y() < -0.5 || p.x() >= f->frame.bgr.cols - 0.5 || p.y() >= f->frame.bgr.rows - 0.5) return std::nullopt;
  return p;
}

std::optional<PixelReadout> DisplayController::Read(const QPointF& view_px) const {
  const auto p = ToFramePixel(view_px);
  if (!p) return std::nullopt;
  const std::shared_ptr<const LiveFrame> f = live_->current();
  PixelReadout r;
  r.u = std::clamp(static_cast<int>(std::lround(p->x())), 0, f->frame.bgr.cols - 1);
  r.v = std::clamp(static_cast<int>(std::lround(p->y())), 0, f->frame.bgr.rows - 1);
  r.bgr = f->frame.bgr.at<cv::Vec3b>(r.v, r.u);
  cv::Mat one(1, 1, CV_8UC3, r.bgr), hsv;
  cv::cvtColor(one, hsv, cv::COLOR_BGR2HSV);
  r.hsv = hsv.at<cv::Vec3b>(0, 0);
  if (f->frame.has_pose && f->camera)
    r.ground_m = vision::Projection(*f->camera, f->frame.ego_from_camera).PixelToGround(*p, 50.0);
  return r;
}

QString DisplayController::ReadoutText(const QPointF& view_px) const {
  const auto r = Read(view_px);
  if (!r) return {};
  QString t = tr("u %1  v %2  |  BGR %3 %4 %5  |  HSV %6 %7 %8")
                  .arg(r->u)
                  .arg(r->v)
                  .arg(r->bgr[0])
                  .arg(r->bgr[1])
                  .arg(r->bgr[2])
                  .arg(r->hsv[0])
                  .arg(r->hsv[1])
                  .arg(r->hsv[2]);
  if (r->ground_m) t += tr("  |  ground %1, %2 m").arg(r->ground_m->x(), 0, 'f', 2).arg(r->ground_m->y(), 0, 'f', 2);
  return t;
}

}  // namespace sv::widgets
