#include "widgets/live/live_controller.h"

#include <QDir>
#include <QStandardPaths>
#include <cmath>
#include <filesystem>

#include "vision/io/recording.h"
#include "vision/synth/synth_recording.h"
#include "widgets/core/error_text.h"
#include "widgets/core/queued_call.h"

namespace sv::widgets {

LiveController::LiveController(std::optional<vision::CameraModel> camera, vision::PipelineConfig config, QObject* parent)
    : QObject(parent), camera_(std::move(camera)), config_(std::move(config)) {}

LiveController::~LiveController() {
  if (demo_cancel_) *demo_cancel_ = true;
  if (demo_render_.joinable()) demo_render_.join();
  Close();
  for (Retiring& r : retiring_)
    if (r.thread.joinable()) r.thread.join();
}

std::optional<vision::InputKind> LiveController::kind() const {
  if (!worker_) return std::nullopt;
  return worker_->input().kind;
}

std::optional<int64_t> LiveController::frame_count() const { return worker_ ? worker_->frame_count() : std::nullopt; }

void LiveController::Retire(std::unique_ptr<LiveWorker> worker) {
  if (!worker) return;
  worker->DropCallbacks();
  worker->RequestStop();
  for (auto it = retiring_.begin(); it != retiring_.end();) {
    if (*it->done) {
      it->thread.join();
      it = retiring_.erase(it);
    } else {
      ++it;
    }
  }
  auto done = std::make_shared<std::atomic<bool>>(false);
  retiring_.push_back({std::thread([w = std::move(worker), done]() mutable {
                         w.reset();
                         *done = true;
                       }),
                       done});
}

void LiveController::Close() {
  ++generation_;
  Retire(std::move(worker_));
  input_.clear();
  description_.clear();
  current_.reset();
  status_ = {};
}

QString LiveController::Open(const QString& input, bool playing) {
  vision::OpenInputOptions options;  // loop is the worker's (SetLoop), not the source's
  auto opened = vision::OpenFrameSource(input.toStdString(), options);
  if (!opened) return ErrorText(opened);
  OpenSource(std::move(opened).value(), input, playing);
  return {};
}

void LiveController::OpenSource(vision::OpenedInput opened, const QString& input, bool playing) {
  Close();
  description_ = QString::fromStdString(opened.source->Describe());
  input_ = input;
  worker_ = std::make_unique<LiveWorker>(std::move(opened), camera_, config_, kStandInHfovDeg * M_PI / 180.0);
  worker_->SetLoop(loop_);
  worker_->SetSpeed(speed_);
  status_ = worker_->status();
  const uint64_t gen = ++generation_;
  LiveWorker::Callbacks cb;
  cb.result_ready = [this, gen] {
    PostQueued(this, [this, gen] { if (gen == generation_) TakeResult(); });
  };
  cb.status_changed = [this, gen](const LiveStatus& s) {
    PostQueued(this, [this, gen, s] {
      if (gen != generation_) return;
      status_ = s;
      emit StatusChanged();
    });
  };
  worker_->Start(std::move(cb), playing);
  emit InputChanged();
  emit StatusChanged();
}

QString LiveController::DemoFolder() {
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  return QDir(cache).filePath("default-recording-v1");
}

void LiveController::OpenDemo(bool playing) {
  const std::filesystem::path dir = DemoFolder().toStdString();
  if (vision::IsRecordingFolder(dir)) {
    const QString why = Open(QString::fromStdString(dir.string()), playing);
    if (!why.isEmpty()) emit DemoFailed(why);
    return;
  }
  if (demo_render_.joinable()) return;  // already rendering
  QDir().mkpath(QString::fromStdString(dir.parent_path().string()));
  demo_cancel_ = std::make_shared<std::atomic<bool>>(false);
  // Rendered into a temporary folder first and renamed, so an interrupted render is never taken
  // for a finished recording. The thread reaches this object only through queued calls, and the
  // destructor cancels and joins it first.
  demo_render_ = std::thread([this, dir, playing, cancel = demo_cancel_] {
    const std::filesystem::path tmp = dir.string() + ".partial";
    std::error_code ec;
    std::filesystem::remove_all(tmp, ec);
    vision::SynthOptions o;
    o.out = tmp;
    o.frames = 40;
    o.seed = 1;
    auto r = vision::WriteSynthRecording(o, [this, cancel](int64_t done, int64_t total) {
      if (*cancel) return false;
      PostQueued(this, [this, done, total] { emit DemoProgress(static_cast<int>(done), static_cast<int>(total)); });
      return true;
    });
    if (*cancel) {
      std::filesystem::remove_all(tmp, ec);
      return;
    }
    QString error;
    if (!r) {
      error = ErrorText(r);
    } else {
      std::filesystem::rename(tmp, dir, ec);
      if (ec) error = QString::fromStdString(dir.string() + ": " + ec.message());
    }
    PostQueued(this, [this, dir, playing, error] {
      if (demo_render_.joinable()) demo_render_.join();
      if (!error.isEmpty()) {
        emit DemoFailed(error);
        return;
      }
      const QString why = Open(QString::fromStdString(dir.string()), playing);
      if (!why.isEmpty()) emit DemoFailed(why);
    });
  });
}

void LiveController::TakeResult() {
  if (!worker_) return;
  auto latest = worker_->TakeLatest();
  if (!latest) return;
  current_ = std::move(latest);
  ++frames_shown_;
  emit FrameChanged();
}

void LiveController::SetConfig(const vision::PipelineConfig& config) {
  config_ = config;
  ++config_serial_;
  if (worker_) worker_->SetConfig(config_, config_serial_);
}

void LiveController::SetCamera(std::optional<vision::CameraModel> camera, bool now) {
  camera_ = std::move(camera);
  if (now && worker_ && camera_) worker_->SetCamera(*camera_);
}

void LiveController::Play() { if (worker_) worker_->Play(); }
void LiveController::Pause() { if (worker_) worker_->Pause(); }
void LiveController::TogglePlay() { if (worker_) worker_->TogglePlay(); }
void LiveController::Step(int delta) { if (worker_) worker_->Step(delta); }
void LiveController::Seek(int64_t index) { if (worker_) worker_->Seek(index); }
void LiveController::SetSpeed(double factor) {
  speed_ = factor;
  if (worker_) worker_->SetSpeed(factor);
}
void LiveController::SetLoop(bool loop) {
  loop_ = loop;
  if (worker_) worker_->SetLoop(loop);
}
void LiveController::StartRecording(const QString& folder) { if (worker_) worker_->StartRecording(folder.toStdString()); }
void LiveController::StopRecording() { if (worker_) worker_->StopRecording(); }

}  // namespace sv::widgets
