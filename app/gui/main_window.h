#pragma once
// The GUI's main window: a live view of a frame source (image folder, video, V4L2 camera) with the
// vision overlay drawn by the worker thread. Panels for the calibration and tuning workflows are
// added per workflow (one widget + one controller each), not into this class.
#include <QLabel>
#include <QMainWindow>
#include <memory>
#include <optional>

#include "vision/camera/camera.h"
#include "vision/pipeline/pipeline_config.h"
#include "vision/pipeline/pipelines_by_size.h"
#include "widgets/image_view.h"
#include "widgets/live/frame_worker.h"

namespace sv::app {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `camera`: for inputs that do not carry their own (recordings do); `config`: the pipeline's.
  MainWindow(vision::Camera camera, vision::PipelineConfig config, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens an input ("camera:N", "/dev/videoN", a recording folder, a folder of images or a video
  // file); a bad input is reported in the status bar and a message box (when interactive), never
  // a crash.
  bool OpenInput(const QString& input, bool interactive = true);
  // The built-in default input: a rendered recording in the user's cache folder, rendered on a
  // background thread the first time (the window stays responsive meanwhile).
  void OpenDefaultRecording(bool interactive = true);
  int frames_shown() const { return frames_shown_; }

 signals:
  void FrameShown(int count);

 private:
  void ShowLatest();
  void BuildMenus();

  vision::Camera camera_;
  vision::PipelineConfig config_;
  widgets::ImageView* view_ = nullptr;
  QLabel* status_ = nullptr;
  std::unique_ptr<widgets::FrameWorker> worker_;
  // The current input's pipelines (one per frame size), shared with its worker thread; only
  // IsStandIn, which reads the fixed camera, is called here.
  std::shared_ptr<vision::PipelinesBySize> pipelines_;
  int frames_shown_ = 0;
};

}  // namespace sv::app
