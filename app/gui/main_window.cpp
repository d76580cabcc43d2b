#include "app/gui/main_window.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <opencv2/imgproc.hpp>

#include "vision/geometry/projection.h"
#include "vision/io/file_sources.h"
#include "vision/io/reconnecting_source.h"
#include "vision/io/v4l2_camera_source.h"
#include "widgets/image_conversion.h"

namespace sv::app {
namespace {

// Draws what the geometry knows about the frame: the horizon through the lens model.
cv::Mat Annotate(const vision::Camera& camera, const vision::Frame& frame) {
  cv::Mat out = frame.bgr.clone();
  if (frame.bgr.cols != camera.width() || frame.bgr.rows != camera.height()) return out;
  const vision::Projection proj(camera, frame.ego_from_camera);
  for (const auto& poly : proj.Horizon(4.0)) {
    std::vector<cv::Point> pts;
    for (const auto& p : poly) pts.emplace_back(cvRound(p.x()), cvRound(p.y()));
    cv::polylines(out, pts, false, cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace

MainWindow::MainWindow(vision::Camera camera, QWidget* parent) : QMainWindow(parent), camera_(std::move(camera)) {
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
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

bool MainWindow::OpenInput(const QString& input, bool interactive) {
  if (worker_) worker_->Stop();
  worker_.reset();
  std::unique_ptr<vision::FrameSource> source;
  std::string error;
  const std::string in = input.toStdString();
  if (input.startsWith("camera:") || input.startsWith("/dev/video")) {
    vision::V4l2CameraOptions o;
    o.device = input.startsWith("camera:") ? in.substr(7) : in;
    source = std::make_unique<vision::ReconnectingSource>(
        [o]() -> vision::Result<std::unique_ptr<vision::FrameSource>> {
          auto cam = vision::V4l2CameraSource::Open(o);
          if (!cam) return vision::Error{cam.error()};
          return std::unique_ptr<vision::FrameSource>(std::move(cam).value());
        },
        "camera " + vision::V4l2DevicePath(o.device));
  } else if (QFileInfo(input).isDir()) {
    vision::FileSourceOptions o;
    o.loop = true;
    auto s = vision::ImageFolderSource::Open(in, o);
    if (s) source = std::move(s).value(); else error = s.error();
  } else {
    vision::FileSourceOptions o;
    o.loop = true;
    auto s = vision::VideoFileSource::Open(in, o);
    if (s) source = std::move(s).value(); else error = s.error();
  }
  if (!source) {
    status_->setText(QString::fromStdString(error));
    if (interactive) QMessageBox::warning(this, tr("Cannot open input"), QString::fromStdString(error));
    return false;
  }
  status_->setText(QString::fromStdString(source->Describe()));
  const vision::Camera camera = camera_;
  worker_ = std::make_unique<widgets::FrameWorker>(std::move(source),
                                                   [camera](const vision::Frame& f) { return Annotate(camera, f); });
  connect(worker_.get(), &widgets::FrameWorker::ResultReady, this, &MainWindow::ShowLatest, Qt::QueuedConnection);
  connect(worker_.get(), &widgets::FrameWorker::StatusChanged, status_, &QLabel::setText, Qt::QueuedConnection);
  connect(worker_.get(), &widgets::FrameWorker::Finished, status_, &QLabel::setText, Qt::QueuedConnection);
  worker_->Start();
  return true;
}

void MainWindow::ShowLatest() {
  if (!worker_) return;
  auto latest = worker_->TakeLatest();
  if (!latest) return;
  view_->SetImage(widgets::ToQImage(latest->annotated));
  status_->setText(tr("%1  |  frame %2  |  %3 ms")
                       .arg(QString::fromStdString(latest->frame.name))
                       .arg(latest->frames_read)
                       .arg(latest->process_ms, 0, 'f', 1));
  emit FrameShown(++frames_shown_);
}

}  // namespace sv::app
