// soccer-vision: the Qt GUI.
//   soccer-vision [INPUT] [--camera FILE] [--config FILE] [--screenshot FILE.png]
// INPUT is a recording folder, a folder of images, a video file, or a camera ("camera:0",
// "/dev/video0"); without one the built-in demo recording is shown (rendered once into the cache).
// --screenshot saves the window once the first frame is shown, then quits (exit 2 if no frame came).
#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QTimer>
#include <QTranslator>
#include <iostream>

#include "app/gui/main_window.h"
#include "vision/camera/camera_file.h"
#include "vision/core/frame_heap.h"
#include "vision/pipeline/pipeline_config.h"

int main(int argc, char** argv) {
  sv::vision::KeepFrameBuffersInHeap();
  QApplication app(argc, argv);
  QApplication::setApplicationName("soccer-vision");
  QTranslator translator;
  if (translator.load(QLocale(), "soccer_vision", "_", ":/i18n")) QApplication::installTranslator(&translator);

  QCommandLineParser parser;
  parser.setApplicationDescription(QObject::tr("Monocular soccer vision: live view, calibration and tuning"));
  parser.addHelpOption();
  parser.addPositionalArgument("input", QObject::tr("folder of images, video file, or camera:N"));
  const QCommandLineOption camera_opt("camera", QObject::tr("camera file (OpenCV or ROS YAML)"), "file");
  const QCommandLineOption config_opt("config", QObject::tr("pipeline config (YAML)"), "file");
  const QCommandLineOption shot_opt("screenshot", QObject::tr("save a screenshot of the window and quit"), "png");
  parser.addOptions({camera_opt, config_opt, shot_opt});
  parser.process(app);

  // A bad input file: one line on stderr, a message box unless headless, exit code 2.
  auto refuse = [&](const QString& title, const std::string& message) {
    std::cerr << "soccer-vision: " << message << "\n";
    if (!parser.isSet(shot_opt)) QMessageBox::critical(nullptr, title, QString::fromStdString(message));
    return 2;
  };
  sv::vision::CameraModel model = sv::vision::DefaultWideAngleCamera();
  if (parser.isSet(camera_opt)) {
    auto file = sv::vision::ReadCameraFile(parser.value(camera_opt).toStdString());
    if (!file) return refuse(QObject::tr("Bad camera file"), file.error());
    model = file->camera;
  }
  sv::vision::PipelineConfig config;
  if (parser.isSet(config_opt)) {
    auto c = sv::vision::ReadPipelineConfig(parser.value(config_opt).toStdString());
    if (!c) return refuse(QObject::tr("Bad pipeline config"), c.error());
    config = c.value();
  }
  sv::app::MainWindow window{sv::vision::Camera(model), config};
  window.show();
  const bool headless_shot = parser.isSet(shot_opt);
  if (!parser.positionalArguments().isEmpty()) {
    if (!window.OpenInput(parser.positionalArguments().first(), !headless_shot) && headless_shot) {
      std::cerr << "soccer-vision: cannot open " << parser.positionalArguments().first().toStdString() << "\n";
      return 2;
    }
  } else {
    window.OpenDefaultRecording(!headless_shot);
  }
  if (headless_shot) {
    const QString path = parser.value(shot_opt);
    auto save = [&window, path] {
      if (!window.grab().save(path)) {
        std::cerr << "soccer-vision: cannot write screenshot " << path.toStdString() << "\n";
        QApplication::exit(2);
        return;
      }
      QApplication::exit(0);
    };
    QObject::connect(&window, &sv::app::MainWindow::FrameShown, &window, [save](int n) {
      if (n == 3) QTimer::singleShot(100, save);
    });
    QTimer::singleShot(60000, &window, [] {
      std::cerr << "soccer-vision: no frame arrived within 60 s\n";
      QApplication::exit(2);
    });
  }
  return QApplication::exec();
}
