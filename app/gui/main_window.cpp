#include "app/gui/main_window.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QPointer>
#include <QStandardPaths>
#include <filesystem>
#include <thread>

#include "vision/geometry/projection.h"
#include "vision/io/recording.h"
#include "vision/pipeline/overlay.h"
#include "vision/pipeline/pipeline.h"
#include "vision/pipeline/pipelines_by_size.h"
#include "vision/synth/synth_recording.h"
#include "vision/io/open_frame_source.h"
#include "widgets/image_conversion.h"

namespace sv::app {
namespace {

// Frames of a size the input's camera does not have (foreign images) get a pinhole stand-in of
// this field of view, as in the CLI's overlay.
constexpr double kStandInHfovDeg = 70.0;

// Runs the pipeline on a frame and draws its detections (and the horizon) onto a copy. Runs on
// the worker thread.
cv::Mat Annotate(vision::PipelinesBySize& pipelines, const vision::Frame& frame) {
  cv::Mat out = frame.bgr.clone();
  if (frame.bgr.type() != CV_8UC3 || frame.bgr.empty()) return out;
  const vision::Pipeline& pipeline = pipelines.For(frame.bgr.size());
  const vision::Detections d = pipeline.Process(frame);
  vision::OverlayOptions o;
  o.horizon = frame.has_pose;
  vision::DrawDetections(out, d, vision::Projection(pipeline.camera(), frame.ego_from_camera), o);
  return out;
}

}  // namespace

MainWindow::MainWindow(vision::Camera camera, vision::PipelineConfig config, QWidget* parent)
    : QMainWindow(parent), camera_(std::move(camera)), config_(std::move(config)) {
  setWindowTitle(tr("Soccer Vision"));
  view_ = new widgets::ImageView(this);
  setCentralWidget(view_);
  status_ = new QLabel(tr("No input. Open a recording, a video or a camera from the File menu."), this);
  statusBar()->addWidget(status_, 1);
  BuildMenus();
  resize(960, 760);
}

MainWindow::~MainWindow() {
  if (worker_) worker_->Stop();
}

void MainWindow::BuildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open &folder..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a folder of images"));
    if (!dir.isEmpty()) OpenInput(dir);
  });
  file->addAction(tr("Open &video..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open a video"), {}, tr("Videos (*.avi *.mp4 *.mkv *.mov);;All files (*)"));
    if (!f.isEmpty()) OpenInput(f);
  });
  file->addAction(tr("Open &camera..."), this, [this] {
    bool ok = false;
    const QString dev = QInputDialog::getText(this, tr("Open a camera"), tr("Device (index or /dev path):"), QLineEdit::Normal, "0", &ok);
    if (ok && !dev.isEmpty()) OpenInput("camera:" + dev);
  });
  file->addAction(tr("Open the &demo recording"), this, [this] { OpenDefaultRecording(); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

bool MainWindow::OpenInput(const QString& input, bool interactive) {
  if (worker_) worker_->Stop();
  worker_.reset();
  vision::OpenInputOptions options;
  options.loop = true;
  auto opened = vision::OpenFrameSource(input.toStdString(), options);
  std::unique_ptr<vision::FrameSource> source;
  std::string error = opened.error();
  std::optional<vision::CameraModel> model;  // the input's own camera, when it has one
  if (opened) {
    model = opened->camera;
    source = std::move(opened).value().source;
  }
  if (!source) {
    status_->setText(QString::fromStdString(error));
    if (interactive) QMessageBox::warning(this, tr("Cannot open input"), QString::fromStdString(error));
    return false;
  }
  status_->setText(QString::fromStdString(source->Describe()));
  pipelines_ = std::make_shared<vision::PipelinesBySize>(model ? *model : camera_.model(), config_, kStandInHfovDeg * M_PI / 180.0);
  worker_ = std::make_unique<widgets::FrameWorker>(std::move(source),
                                                   [pipelines = pipelines_](const vision::Frame& f) { return Annotate(*pipelines, f); });
  connect(worker_.get(), &widgets::FrameWorker::ResultReady, this, &MainWindow::ShowLatest, Qt::QueuedConnection);
  connect(worker_.get(), &widgets::FrameWorker::StatusChanged, status_, &QLabel::setText, Qt::QueuedConnection);
  connect(worker_.get(), &widgets::FrameWorker::Finished, status_, &QLabel::setText, Qt::QueuedConnection);
  worker_->Start();
  return true;
}

void MainWindow::OpenDefaultRecording(bool interactive) {
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  const std::filesystem::path dir = std::filesystem::path(cache.toStdString()) / "default-recording-v1";
  if (vision::IsRecordingFolder(dir)) {
    OpenInput(QString::fromStdString(dir.string()), interactive);
    return;
  }
  status_->setText(tr("Rendering the demo recording (once; it is kept in %1)...").arg(cache));
  QDir().mkpath(cache);
  // Rendered into a temporary folder first and renamed, so an interrupted render is never mistaken
  // for a finished recording.
  // The window may close before the render ends: the thread only touches it through a guarded
  // pointer, on the GUI thread.
  QPointer<MainWindow> self(this);
  std::thread([self, dir, interactive] {
    const std::filesystem::path tmp = dir.string() + ".partial";
    std::error_code ec;
    std::filesystem::remove_all(tmp, ec);
    vision::SynthOptions o;
    o.out = tmp;
    o.frames = 40;
    o.seed = 1;
    auto r = vision::WriteSynthRecording(o);
    QString error;
    if (!r) {
      error = QString::fromStdString(r.error());
    } else {
      std::filesystem::rename(tmp, dir, ec);
      if (ec) error = QString::fromStdString(dir.string() + ": " + ec.message());
    }
    if (!self) return;
    QMetaObject::invokeMethod(self, [self, dir, interactive, error] {
      if (!self) return;
      if (!error.isEmpty()) {
        self->status_->setText(error);
        if (interactive) QMessageBox::warning(self, tr("Cannot render the demo recording"), error);
        return;
      }
      self->OpenInput(QString::fromStdString(dir.string()), interactive);
    }, Qt::QueuedConnection);
  }).detach();
}

void MainWindow::ShowLatest() {
  if (!worker_) return;
  auto latest = worker_->TakeLatest();
  if (!latest) return;
  view_->SetImage(widgets::ToQImage(latest->annotated));
  // What the detections rest on, when it is less than a calibrated camera and a pose.
  QString basis;
  const cv::Size size = latest->frame.bgr.size();
  if (pipelines_ && pipelines_->IsStandIn(size))
    basis += tr("  |  no camera for %1x%2: a %3° pinhole stand-in").arg(size.width).arg(size.height).arg(kStandInHfovDeg);
  if (!latest->frame.has_pose) basis += tr("  |  no pose: image-space rules only");
  status_->setText(tr("%1  |  frame %2  |  %3 ms")
                       .arg(QString::fromStdString(latest->frame.name))
                       .arg(latest->frames_read)
                       .arg(latest->process_ms, 0, 'f', 1) +
                   basis);
  emit FrameShown(++frames_shown_);
}

}  // namespace sv::app
