#pragma once
// LiveController: the live view's logic, which the panels and the transport bar talk to (not the
// main window): the current input and its worker thread, the transport, the config the pipeline
// runs with, and the latest processed frame. The UI thread never waits for the worker: commands
// are posted, results arrive by a queued call and are swapped out of the worker's slot. Switching
// inputs hands the old worker to a thread that stops it, so a stuck camera cannot freeze the GUI.
// Testable without a window.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "vision/camera/camera_model.h"
#include "vision/pipeline/pipeline_config.h"
#include "widgets/live/live_frame.h"
#include "widgets/live/live_worker.h"

namespace sv::widgets {

class LiveController : public QObject {
  Q_OBJECT

 public:
  // `camera`: the camera file the user gave (for inputs without their own camera); `config`: the
  // pipeline's, must pass Check().
  LiveController(std::optional<vision::CameraModel> camera, vision::PipelineConfig config, QObject* parent = nullptr);
  ~LiveController() override;

  // Opens an input (OpenFrameSource's forms). On failure the previous input keeps running and the
  // returned text (translated) says why; on success it is empty.
  QString Open(const QString& input, bool playing = true);
  // Opens a source that is already open (a test's fault-injecting source, say); `input` names it.
  void OpenSource(vision::OpenedInput opened, const QString& input, bool playing = true);
  // The built-in demo recording in the user's cache folder: opened at once when it exists, else
  // rendered on a background thread first (DemoProgress reports; cancelled when this goes away).
  void OpenDemo(bool playing = true);
  static QString DemoFolder();
  void Close();

  bool has_input() const { return worker_ != nullptr; }
  QString input() const { return input_; }
  QString description() const { return description_; }
  std::optional<vision::InputKind> kind() const;
  bool seekable() const { return frame_count().has_value(); }
  std::optional<int64_t> frame_count() const;
  const LiveStatus& status() const { return status_; }

  // The newest processed frame (null before the first); valid until the next FrameChanged.
  std::shared_ptr<const LiveFrame> current() const { return current_; }
  int64_t frames_shown() const { return frames_shown_; }

  // The config the pipeline runs with from the next frame on (re-processing a paused frame).
  void SetConfig(const vision::PipelineConfig& config);
  const vision::PipelineConfig& config() const { return config_; }
  uint64_t config_serial() const { return config_serial_; }
  // The user's camera file: for inputs without a camera of their own. With `now`, the running input
  // uses it from the next frame too (a fresh calibration), even if it came with its own.
  void SetCamera(std::optional<vision::CameraModel> camera, bool now = false);
  const std::optional<vision::CameraModel>& camera() const { return camera_; }

  // Transport.
  void Play();
  void Pause();
  void TogglePlay();
  void Step(int delta);
  void Seek(int64_t index);
  void SetSpeed(double factor);  // 0: as fast as possible
  void SetLoop(bool loop);
  double speed() const { return speed_; }
  bool loop() const { return loop_; }
  void StartRecording(const QString& folder);
  void StopRecording();

  static constexpr double kStandInHfovDeg = 70.0;

 signals:
  void InputChanged();           // a new input is open (or none)
  void FrameChanged();           // current() is a new result
  void StatusChanged();          // status() changed
  void DemoProgress(int done, int total);
  void DemoFailed(QString why);

 private:
  void TakeResult();
  void Retire(std::unique_ptr<LiveWorker> worker);

  std::optional<vision::CameraModel> camera_;
  vision::PipelineConfig config_;
  uint64_t config_serial_ = 0;
  std::unique_ptr<LiveWorker> worker_;
  QString input_, description_;
  LiveStatus status_;
  std::shared_ptr<const LiveFrame> current_;
  int64_t frames_shown_ = 0;
  double speed_ = 1.0;
  bool loop_ = true;
  uint64_t generation_ = 0;  // which worker's queued calls are still wanted
  struct Retiring {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::vector<Retiring> retiring_;  // stopping old workers; joined when done, and in the destructor
  std::thread demo_render_;
  std::shared_ptr<std::atomic<bool>> demo_cancel_;
};

}  // namespace sv::widgets
