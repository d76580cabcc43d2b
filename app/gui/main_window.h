#pragma once
// The GUI's main window: a live view of a frame source (image folder, video, V4L2 camera) with the
// vision overlay drawn by the worker thread. Panels for the calibration and tuning workflows are
// added per workflow (one widget + one controller each), not into this class.
#include <QLabel>
#include <QMainWindow>
#include <memory>
#include <optional>

#include "vision/camera/camera.h"
#include "widgets/image_view.h"
#include "widgets/live/frame_worker.h"

namespace sv::app {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(vision::Camera camera, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens an input ("camera:N", "/dev/videoN", a folder of images or a video file); a bad input
  // is reported in the status bar and a message box (when interactive), never a crash.
  bool OpenInput(const QString& input, bool interactive = true);
  int frames_shown() const { return frames_shown_; }

 signals:
  void FrameShown(int count);

 private:
  void ShowLatest();
  void BuildMenus();

  vision::Camera camera_;
  widgets::ImageView* view_ = nullptr;
  QLabel* status_ = nullptr;
  std::unique_ptr<widgets::FrameWorker> worker_;
  int frames_shown_ = 0;
};

}  // namespace sv::app
