#include "widgets/live/live_worker.h"

#include <algorithm>
#include <exception>

namespace sv::widgets {

using Clock = std::chrono::steady_clock;

bool LiveWorker::Commands::Any() const {
  return playing || toggle || step != 0 || seek || speed || loop || config || camera || start_recording || stop_recording;
}

LiveWorker::LiveWorker(vision::OpenedInput input, std::optional<vision::CameraModel> camera, vision::PipelineConfig config,
                       double stand_in_hfov_rad)
    : input_(std::move(input)),
      frame_count_(input_.source ? input_.source->FrameCount() : std::nullopt),
      pipelines_(input_.camera ? input_.camera : std::move(camera), std::move(config), stand_in_hfov_rad),
      stand_in_hfov_rad_(stand_in_hfov_rad) {
  status_.connection = input_.kind == vision::InputKind::kCamera ? LiveStatus::Connection::kConnecting : LiveStatus::Connection::kFile;
}

LiveWorker::~LiveWorker() {
  RequestStop();
  Join();
}

void LiveWorker::Start(Callbacks callbacks, bool playing) {
  if (thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(callbacks_mutex_);
    callbacks_ = std::move(callbacks);
  }
  playing_ = playing;
  status_.playing = playing;
  thread_ = std::thread([this] { Run(); });
}

void LiveWorker::RequestStop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
}

void LiveWorker::Join() {
  if (thread_.joinable()) thread_.join();
}

void LiveWorker::DropCallbacks() {
  std::lock_guard<std::mutex> lock(callbacks_mutex_);
  callbacks_ = {};
}

void LiveWorker::Post(const std::function<void(Commands&)>& edit) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    edit(commands_);
  }
  wake_.notify_all();
}

void LiveWorker::Play() { Post([](Commands& c) { c.playing = true; c.toggle = false; }); }
void LiveWorker::Pause() { Post([](Commands& c) { c.playing = false; c.toggle = false; }); }
void LiveWorker::TogglePlay() { Post([](Commands& c) { c.toggle = !c.toggle; }); }
void LiveWorker::Step(int delta) { Post([delta](Commands& c) { c.step += delta; }); }
void LiveWorker::Seek(int64_t index) { Post([index](Commands& c) { c.seek = index; c.step = 0; }); }
void LiveWorker::SetSpeed(double factor) { Post([factor](Commands& c) { c.speed = std::max(0.0, factor); }); }
void LiveWorker::SetLoop(bool loop) { Post([loop](Commands& c) { c.loop = loop; }); }
void LiveWorker::SetConfig(vision::PipelineConfig config, uint64_t serial) {
  std::string why;
  SV_REQUIRE(config.Check(&why), why);
  Post([&](Commands& c) { c.config.emplace(std::move(config), serial); });
}
void LiveWorker::SetCamera(vision::CameraModel camera) {
  Post([&](Commands& c) { c.camera = std::move(camera); });
}

void LiveWorker::StartRecording(std::filesystem::path folder) {
  Post([&](Commands& c) {
    c.start_recording = std::move(folder);
    c.stop_recording = false;
  });
}
void LiveWorker::StopRecording() { Post([](Commands& c) { c.stop_recording = true; c.start_recording.reset(); }); }

std::shared_ptr<const LiveFrame> LiveWorker::TakeLatest() {
  std::lock_guard<std::mutex> lock(mutex_);
  announced_ = false;
  return std::exchange(latest_, nullptr);
}

LiveStatus LiveWorker::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void LiveWorker::SetStatus(const std::function<void(LiveStatus&)>& edit) {
  LiveStatus copy;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    edit(status_);
    copy = status_;
  }
  std::lock_guard<std::mutex> lock(callbacks_mutex_);
  if (callbacks_.status_changed) callbacks_.status_changed(copy);
}

bool LiveWorker::ReadNext(Clock::time_point& next_due) {
  using vision::ReadStatus;
  using Conn = LiveStatus::Connection;
  const Clock::time_point started = Clock::now();
  vision::Frame frame;
  vision::ReadResult r = input_.source->Read(frame);
  if (r.status == ReadStatus::kEnd && loop_ && frame_count_ && input_.source->Seek(0)) r = input_.source->Read(frame);
  switch (r.status) {
    case ReadStatus::kFrame: break;
    case ReadStatus::kEnd:
      playing_ = false;
      SetStatus([&](LiveStatus& s) {
        s.playing = false;
        s.at_end = true;
      });
      return false;
    case ReadStatus::kBadFrame:
      SetStatus([&](LiveStatus& s) { s.message = r.message; });
      return false;
    case ReadStatus::kRetryLater:
      next_due = Clock::now() + r.retry_after;
      SetStatus([&](LiveStatus& s) {
        s.connection = s.connection == Conn::kConnecting ? Conn::kConnecting : Conn::kReconnecting;
        s.message = r.message;
      });
      return false;
    case ReadStatus::kFailed:
      playing_ = false;
      SetStatus([&](LiveStatus& s) {
        s.playing = false;
        s.connection = Conn::kFailed;
        s.message = r.message;
      });
      return false;
  }
  // The pace: the recording's time between this frame and the last, over the speed; cameras pace
  // themselves.
  double period_s = 0;
  if (input_.kind != vision::InputKind::kCamera && speed_ > 0) {
    const double gap = current_ && frame.stamp_s > current_->stamp_s ? frame.stamp_s - current_->stamp_s : 1.0 / 30.0;
    period_s = std::min(gap, 1.0) / speed_;
  }
  next_due = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  if (frame_count_) position_ = frame.index;
  else ++position_;
  current_ = std::move(frame);
  const LiveStatus before = status();
  if (before.at_end || (input_.kind == vision::InputKind::kCamera && before.connection != Conn::kConnected))
    SetStatus([&](LiveStatus& s) {
      s.at_end = false;
      if (input_.kind == vision::InputKind::kCamera) {
        s.connection = Conn::kConnected;
        s.message = input_.device + ": connected";
      }
    });
  return true;
}

void LiveWorker::RecordCurrent() {
  if (!current_) return;
  const vision::Frame& f = *current_;
  if (record_to_) {
    vision::RecordingHeader header;
    header.source = input_.source->Describe();
    const vision::CameraModel camera = pipelines_.IsStandIn(f.bgr.size()) ? vision::PinholeCamera(f.bgr.size(), stand_in_hfov_rad_)
                                                                          : pipelines_.For(f.bgr.size()).camera().model();
    auto w = vision::RecordingWriter::Create(*record_to_, camera, vision::RobotConfig{}, header);
    const std::string folder = record_to_->string();
    record_to_.reset();
    if (!w) {
      SetStatus([&](LiveStatus& s) {
        s.recording = false;
        s.recording_error = w.error();
      });
      return;
    }
    recorder_ = std::move(w).value();
    SetStatus([&](LiveStatus& s) {
      s.recording = true;
      s.recorded_frames = 0;
      s.recording_folder = folder;
      s.recording_error.clear();
    });
  }
  if (!recorder_) return;
  vision::RecordedFrame meta;
  meta.stamp_s = f.stamp_s;
  if (f.has_pose) meta.ego_from_camera = f.ego_from_camera;
  meta.kinematics = f.kinematics;
  vision::Status s = recorder_->Append(f.bgr, meta);
  if (!s) {
    (void)recorder_->Finish();
    recorder_.reset();
    SetStatus([&](LiveStatus& st) {
      st.recording = false;
      st.recording_error = s.error();
    });
    return;
  }
  const int64_t n = recorder_->frames_written();
  SetStatus([&](LiveStatus& st) { st.recorded_frames = n; });
}

void LiveWorker::ProcessCurrent(bool reprocessed) {
  if (!current_) return;
  auto out = std::make_shared<LiveFrame>();
  out->frame = *current_;
  out->frame_count = frame_count_;
  out->config_serial = config_serial_;
  out->reprocessed = reprocessed;
  const Clock::time_point t0 = Clock::now();
  try {
    if (out->frame.bgr.type() != CV_8UC3 || out->frame.bgr.empty()) throw std::runtime_error(out->frame.name + ": not an 8-bit colour image");
    const vision::Pipeline& pipeline = pipelines_.For(out->frame.bgr.size());
    out->camera = pipeline.camera();
    out->stand_in = pipelines_.IsStandIn(out->frame.bgr.size());
    out->detections = pipeline.Process(out->frame, &out->trace);
  } catch (const std::exception& e) {
    // A frame the pipeline refuses (a pose that is not finite, say) must not end the thread: it is
    // shown as it is, with the reason.
    out->refused = e.what();
    out->detections = {};
  }
  out->process_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  bool announce = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out->sequence = ++sequence_;
    latest_ = std::move(out);
    announce = !announced_;
    announced_ = true;
  }
  if (announce) {
    std::lock_guard<std::mutex> lock(callbacks_mutex_);
    if (callbacks_.result_ready) callbacks_.result_ready();
  }
}

void LiveWorker::Run() {
  Clock::time_point next_due = Clock::now();
  // Opened paused, the first frame is still shown (and processed).
  bool first = !playing_;
  while (true) {
    Commands c;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      auto ready = [&] { return stop_.load() || commands_.Any(); };
      if (first) {
        // no wait: show the first frame at once
      } else if (playing_) {
        wake_.wait_until(lock, next_due, ready);
      } else {
        wake_.wait(lock, ready);
      }
      if (stop_) break;
      std::swap(c, commands_);
    }
    // Nothing may end this thread but a stop: whatever throws is reported and the loop goes on.
    try {
      if (std::exchange(first, false)) {
        if (ReadNext(next_due)) ProcessCurrent(false);
      }
      Turn(c, next_due);
    } catch (const std::exception& e) {
      playing_ = false;
      const std::string why = e.what();
      SetStatus([&](LiveStatus& s) {
        s.playing = false;
        s.message = why;
      });
    }
  }
  if (recorder_) {
    (void)recorder_->Finish();
    recorder_.reset();
  }
}

void LiveWorker::Turn(Commands& c, Clock::time_point& next_due) {
  {
    bool reprocess = false, read = false;
    if (c.config) {
      pipelines_.SetConfig(std::move(c.config->first));
      config_serial_ = c.config->second;
      reprocess = current_.has_value();
    }
    if (c.camera) {
      pipelines_ = vision::PipelinesBySize(std::move(*c.camera), pipelines_.config(), stand_in_hfov_rad_);
      reprocess = current_.has_value();
    }
    if (c.loop) loop_ = *c.loop;
    if (c.speed) speed_ = *c.speed;
    const bool was_playing = playing_;
    if (c.playing) playing_ = *c.playing;
    if (c.toggle) playing_ = !playing_;
    if (c.stop_recording && recorder_) {
      (void)recorder_->Finish();
      recorder_.reset();
      SetStatus([](LiveStatus& s) { s.recording = false; });
    }
    if (c.stop_recording) record_to_.reset();
    if (c.start_recording) record_to_ = std::move(c.start_recording);
    if (c.seek && frame_count_) {
      const int64_t target = std::clamp<int64_t>(*c.seek, 0, *frame_count_ - 1);
      if (input_.source->Seek(target)) read = ReadNext(next_due);
    }
    if (c.step != 0) {
      playing_ = false;
      if (c.step > 0 && (!frame_count_ || position_ + 1 < *frame_count_ || loop_)) {
        for (int k = 0; k < c.step; ++k) read = ReadNext(next_due) || read;
      } else if (frame_count_ && current_) {
        int64_t target = position_ + c.step;
        if (loop_) target = ((target % *frame_count_) + *frame_count_) % *frame_count_;
        target = std::clamp<int64_t>(target, 0, *frame_count_ - 1);
        if (target != position_ && input_.source->Seek(target)) read = ReadNext(next_due);
      }
    }
    if (playing_ != was_playing || c.playing || c.toggle || c.step != 0) {
      const bool p = playing_;
      SetStatus([p](LiveStatus& s) { s.playing = p; });
      if (playing_ && !was_playing) next_due = Clock::now();
    }
    if (!read && playing_ && Clock::now() >= next_due) read = ReadNext(next_due);
    if (read) {
      RecordCurrent();
      ProcessCurrent(false);
    } else if (reprocess) {
      ProcessCurrent(true);
    }
  }
}

}  // namespace sv::widgets
