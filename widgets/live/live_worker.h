#pragma once
// LiveWorker: the live thread (DESIGN.md, convention 8), Qt-free. It owns the frame source and the
// pipelines, and runs the transport: play at the recording's pace (times a speed factor, or as
// fast as it can), pause, step, seek, loop. Each processed frame is written into a mutex-guarded
// "latest" slot and announced by a cheap callback; the GUI takes the lock only to swap the result
// out. Commands (play, seek, a new config, ...) are posted by value and never wait for the
// pipeline; while paused, a new config re-processes the current frame, so an edit shows at once.
// A live camera can be recorded into a recording folder (recording.h) as it is shown.
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "vision/io/open_frame_source.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline_config.h"
#include "vision/pipeline/pipelines_by_size.h"
#include "widgets/live/live_frame.h"

namespace sv::widgets {

class LiveWorker {
 public:
  struct Callbacks {
    std::function<void()> result_ready;                     // a new result can be taken (called at most once until taken)
    std::function<void(const LiveStatus&)> status_changed;  // on every change of the status
  };

  // `input`: an opened source; `camera`: for frame sizes the input has no camera for (the input's
  // own camera, else the user's camera file) — other sizes get a pinhole stand-in of
  // `stand_in_hfov_rad`. `config` must pass Check().
  LiveWorker(vision::OpenedInput input, std::optional<vision::CameraModel> camera, vision::PipelineConfig config,
             double stand_in_hfov_rad);
  ~LiveWorker();  // RequestStop + Join
  LiveWorker(const LiveWorker&) = delete;
  LiveWorker& operator=(const LiveWorker&) = delete;

  // Starts the thread, paused or playing.
  void Start(Callbacks callbacks, bool playing = true);
  void RequestStop();  // returns at once; the thread ends after its current frame
  void Join();
  // After this returns no callback is called any more (for handing the worker to a thread that
  // joins it while its owner goes away).
  void DropCallbacks();

  // Transport; each returns at once.
  void Play();
  void Pause();
  void TogglePlay();
  void Step(int delta);         // pauses, then moves delta frames (back only on seekable sources)
  void Seek(int64_t index);     // seekable sources: the frame `index` next (keeps playing or paused)
  void SetSpeed(double factor); // of the recording's pace; 0: as fast as the pipeline goes
  void SetLoop(bool loop);      // files: start again at the end
  // The config from the next frame on (re-processing the current one while paused); `serial`
  // is handed back in LiveFrame::config_serial. Must pass Check().
  void SetConfig(vision::PipelineConfig config, uint64_t serial);
  // From the next frame on, frames of this camera's size use it (a new calibration), even where the
  // input came with a camera of its own; re-processes the current frame while paused. Its lookup
  // tables are built on the worker thread.
  void SetCamera(vision::CameraModel camera);
  // Records every frame read from now on into `folder` (a new recording, created at the next frame;
  // its camera.yaml is the camera the pipeline uses for that frame's size), until StopRecording.
  // The outcome shows in LiveStatus.
  void StartRecording(std::filesystem::path folder);
  void StopRecording();

  // The newest result since the last call, if any.
  std::shared_ptr<const LiveFrame> TakeLatest();
  LiveStatus status() const;
  const vision::OpenedInput& input() const { return input_; }  // its source is the thread's: do not read it
  std::optional<int64_t> frame_count() const { return frame_count_; }

 private:
  struct Commands {
    std::optional<bool> playing;
    bool toggle = false;
    int step = 0;
    std::optional<int64_t> seek;
    std::optional<double> speed;
    std::optional<bool> loop;
    std::optional<std::pair<vision::PipelineConfig, uint64_t>> config;
    std::optional<vision::CameraModel> camera;
    std::optional<std::filesystem::path> start_recording;
    bool stop_recording = false;
    bool Any() const;
  };

  void Run();
  // One turn of the loop: the commands, then the next frame when one is due.
  void Turn(Commands& commands, std::chrono::steady_clock::time_point& next_due);
  void Post(const std::function<void(Commands&)>& edit);
  // Reads the next frame into current_; false when there was none (end, failure, retry).
  bool ReadNext(std::chrono::steady_clock::time_point& next_due);
  void ProcessCurrent(bool reprocessed);
  void SetStatus(const std::function<void(LiveStatus&)>& edit);
  void RecordCurrent();

  vision::OpenedInput input_;
  std::optional<int64_t> frame_count_;
  vision::PipelinesBySize pipelines_;
  double stand_in_hfov_rad_;
  uint64_t config_serial_ = 0;

  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;  // guards commands_, latest_, status_
  std::condition_variable wake_;
  Commands commands_;
  std::shared_ptr<const LiveFrame> latest_;
  bool announced_ = false;  // result_ready called and latest_ not taken yet
  LiveStatus status_;

  std::mutex callbacks_mutex_;
  Callbacks callbacks_;

  // Thread state.
  std::optional<vision::Frame> current_;
  int64_t position_ = -1;  // index of current_ in the source
  bool playing_ = true, loop_ = true;
  double speed_ = 1.0;
  uint64_t sequence_ = 0;
  std::optional<std::filesystem::path> record_to_;  // recording asked for, writer not created yet
  std::unique_ptr<vision::RecordingWriter> recorder_;
};

}  // namespace sv::widgets
