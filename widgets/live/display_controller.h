#pragma once
// DisplayController: what the image view shows of the current frame: the view mode (the camera
// image, undistorted through the lookup table, a colour class's mask, the line stage's edges),
// which detectors' overlays are drawn, one highlighted detection, and a colour class's mask laid
// over the image with the pixels its last change added or removed (for the Colours panel). It
// composes on the UI thread from the latest LiveFrame (a few ms) and hands the view an image and
// shapes. Also turns view pixels back into frame pixels and reads them out (u, v, BGR, HSV, ground).
#include <QImage>
#include <QObject>
#include <QString>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "vision/camera/undistorted_view.h"
#include "vision/pipeline/overlay.h"
#include "widgets/image/image_view.h"
#include "widgets/live/live_controller.h"

namespace sv::widgets {

enum class ViewMode { kCamera, kUndistorted, kGreenMask, kWhiteMask, kBlackMask, kEdges };
inline constexpr int kViewModeCount = 6;

// Shapes a panel draws over the frame (board corners, projected field lines, clicked points), in
// frame pixels like the detections' overlay; asked for on every frame, on the UI thread, so it
// must be quick.
using OverlayProvider = std::function<std::vector<vision::OverlayShape>(const LiveFrame& frame)>;

// A colour class's mask over the image (the Colours panel's view).
struct MaskOverlay {
  std::string colour_class = "green";  // ColourClasses() key
  double opacity = 0.5;                // 0..1
  bool show_changes = true;            // the pixels the last range change added (green) and removed (red)
};

// What the pixel under the cursor holds.
struct PixelReadout {
  int u = 0, v = 0;                   // frame pixel
  cv::Vec3b bgr, hsv;
  std::optional<Eigen::Vector2d> ground_m;  // ego, when the frame has a pose and the ray meets the ground
};

class DisplayController : public QObject {
  Q_OBJECT

 public:
  DisplayController(LiveController* live, ImageView* view, QObject* parent = nullptr);

  void SetMode(ViewMode mode);
  ViewMode mode() const { return mode_; }
  void SetOverlay(const vision::OverlayOptions& options);
  const vision::OverlayOptions& overlay() const { return overlay_; }
  void SetHighlight(std::optional<std::pair<vision::OverlayLayer, int>> highlight);
  void SetMaskOverlay(std::optional<MaskOverlay> overlay);
  const std::optional<MaskOverlay>& mask_overlay() const { return mask_overlay_; }
  // A panel's shapes over the frame, drawn after the detections; an empty provider removes them.
  void SetOverlayProvider(const QString& owner, OverlayProvider provider);

  // The frame pixel a view pixel shows (they differ in the undistorted mode); nullopt off the frame.
  std::optional<Eigen::Vector2d> ToFramePixel(const QPointF& view_px) const;
  std::optional<PixelReadout> Read(const QPointF& view_px) const;
  // "u 312  v 240 | BGR 34 120 40 | HSV 56 183 120 | ground 1.23, -0.40 m", translated.
  QString ReadoutText(const QPointF& view_px) const;

  // Pixels the last change of the overlaid class's range added and removed on this frame (0 when
  // the frame changed since); for tests and the panel's summary.
  int changed_added() const { return added_; }
  int changed_removed() const { return removed_; }
  // The composed image as last handed to the view.
  const QImage& composed() const { return composed_; }

  static QString ModeName(ViewMode mode);
  // A colour class's mask of a frame: the pipeline's own (its trace); for a class the pipeline did
  // not compute on that frame (the ball's colour with the ball stage off), the config's range
  // applied to the frame here.
  cv::Mat ClassMask(const LiveFrame& f, const std::string& colour_class) const;

 public slots:
  void Refresh();

 signals:
  void ModeChanged(ViewMode mode);
  void OverlayChanged();
  void Composed();  // the view got a new image

 private:
  // The undistorted view of the frame's camera (built once per camera); nullptr without a camera
  // or for a frame of another size.
  const vision::UndistortedView* Undistortion(const LiveFrame& f);
  // The frame's picture in the current mode, under the Colours panel's mask, undistorted in that
  // mode; `missing` says why there is nothing to show when so.
  cv::Mat ComposeImage(const LiveFrame& f, QString& missing);

  LiveController* live_;
  ImageView* view_;
  ViewMode mode_ = ViewMode::kCamera;
  vision::OverlayOptions overlay_;
  std::optional<std::pair<vision::OverlayLayer, int>> highlight_;
  std::optional<MaskOverlay> mask_overlay_;
  std::map<QString, OverlayProvider> providers_;
  // Undistortion maps per camera (their size and focal lengths), built on first use.
  std::map<std::tuple<int, int, double, double, double, double>, std::unique_ptr<vision::UndistortedView>> undistortions_;
  // For the added / removed pixels: the last overlaid mask, of which frame and class.
  cv::Mat last_mask_;
  std::string last_mask_key_;
  uint64_t last_serial_ = 0;
  cv::Mat added_mask_, removed_mask_;
  int added_ = 0, removed_ = 0;
  QImage composed_;
  // Which frame and mode composed_ shows (with the text for a frame that has nothing to show).
  std::weak_ptr<const LiveFrame> shown_frame_;
  ViewMode shown_mode_ = ViewMode::kCamera;
  bool shown_masked_ = false;  // composed_ has the Colours panel's mask in it
  QString shown_missing_;
};

}  // namespace sv::widgets
