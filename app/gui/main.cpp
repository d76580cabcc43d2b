// soccer-vision: the Qt GUI (the workbench).
//   soccer-vision [INPUT] [--camera FILE] [--config FILE] [--lang de|en]
//                 [--panel pipeline|colours|parameters|samples|kinematics|intrinsics] [--screenshot FILE.png [--frames N]]
// INPUT is a recording folder, a folder of images, a video file, or a camera ("camera:0",
// "/dev/video0"); without one the built-in demo recording is shown (rendered once into the cache).
// --panel raises that panel; --screenshot processes N frames (default 3), saves the window and
// quits (exit 2 when no frame came or the file cannot be written). Bad files: one line on stderr,
// a message box when interactive, exit 2.
#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <iostream>

#include "app/gui/main_window.h"
#include "vision/camera/camera_file.h"
#include "vision/core/frame_heap.h"
#include "vision/pipeline/pipeline_config.h"
#include "widgets/core/error_text.h"

int main(int argc, char** argv) {
  sv::vision::KeepFrameBuffersInHeap();
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("soccer-vision"));
  QApplication::setOrganizationName(QStringLiteral("soccer-vision"));

  QCommandLineParser parser;
  parser.setApplicationDescription(QObject::tr("Monocular soccer vision: live view, calibration and tuning"));
  parser.addHelpOption();
  parser.addPositionalArgument(QStringLiteral("input"), QObject::tr("recording, folder of images, video file, or camera:N"));
  const QCommandLineOption camera_opt(QStringLiteral("camera"), QObject::tr("camera file (OpenCV or ROS YAML)"), QStringLiteral("file"));
  const QCommandLineOption config_opt(QStringLiteral("config"), QObject::tr("pipeline config (YAML)"), QStringLiteral("file"));
  const QCommandLineOption lang_opt(QStringLiteral("lang"), QObject::tr("language of the interface: de or en (default: the system's)"),
                                    QStringLiteral("language"));
  const QCommandLineOption panel_opt(QStringLiteral("panel"), QObject::tr("raise this panel: pipeline, colours, parameters, samples, kinematics, intrinsics"),
                                     QStringLiteral("name"));
  const QCommandLineOption shot_opt(QStringLiteral("screenshot"), QObject::tr("save a screenshot of the window and quit"), QStringLiteral("png"));
  const QCommandLineOption frames_opt(QStringLiteral("frames"), QObject::tr("with --screenshot: frames to process first (default 3)"),
                                      QStringLiteral("n"), QStringLiteral("3"));
  parser.addOptions({camera_opt, config_opt, lang_opt, panel_opt, shot_opt, frames_opt});
  parser.process(app);
  const bool headless_shot = parser.isSet(shot_opt);

  // A bad input file: one line on stderr, a message box unless headless, exit code 2.
  auto refuse = [&](const QString& message) {
    std::cerr << "soccer-vision: " << message.toStdString() << "\n";
    if (!headless_shot) QMessageBox::critical(nullptr, QObject::tr("Soccer Vision"), message);
    return 2;
  };
  sv::app::MainWindow::Options options;
  options.remember = !headless_shot;
  QSettings settings;
  QStringList notes;  // files of the last session that cannot be read any more: said, not fatal
  const QString camera_path = parser.isSet(camera_opt) ? parser.value(camera_opt)
                              : options.remember       ? settings.value("files/camera").toString()
                                                       : QString();
  if (!camera_path.isEmpty()) {
    auto file = sv::vision::ReadCameraFile(camera_path.toStdString());
    if (file) {
      options.camera = file->camera;
      options.camera_path = camera_path;
    } else if (parser.isSet(camera_opt)) {
      return refuse(sv::widgets::ErrorText(file));
    } else {
      notes << QObject::tr("The last camera file could not be read: %1").arg(sv::widgets::ErrorText(file));
    }
  }
  const QString config_path = parser.isSet(config_opt) ? parser.value(config_opt)
                              : options.remember       ? settings.value("files/config").toString()
                                                       : QString();
  if (!config_path.isEmpty()) {
    auto c = sv::vision::ReadPipelineConfig(config_path.toStdString());
    if (c) {
      options.config = c.value();
      options.config_path = config_path;
    } else if (parser.isSet(config_opt)) {
      return refuse(sv::widgets::ErrorText(c));
    } else {
      notes << QObject::tr("The last pipeline config could not be read, the defaults are used: %1").arg(sv::widgets::ErrorText(c));
    }
  }
  QString language = parser.isSet(lang_opt) ? parser.value(lang_opt)
                     : options.remember     ? settings.value("ui/language", QLocale().name().left(2)).toString()
                                            : QLocale().name().left(2);
  if (language != "de" && language != "en") {
    if (parser.isSet(lang_opt)) return refuse(QObject::tr("--lang %1: expected de or en").arg(language));
    language = QStringLiteral("en");
  }
  bool frames_ok = false;
  const int frames_wanted = parser.value(frames_opt).toInt(&frames_ok);
  if (!frames_ok || frames_wanted < 1 || frames_wanted > 10000) return refuse(QObject::tr("--frames %1: expected a number from 1 to 10000").arg(parser.value(frames_opt)));

  sv::app::MainWindow window(std::move(options));
  window.SetLanguage(language);
  if (parser.isSet(panel_opt) && !window.ShowPanel(parser.value(panel_opt)))
    return refuse(QObject::tr("--panel %1: no such panel (%2)").arg(parser.value(panel_opt), window.PanelIds().join(QStringLiteral(", "))));
  window.show();
  if (!notes.isEmpty()) QTimer::singleShot(0, &window, [&window, notes] { QMessageBox::warning(&window, QObject::tr("Soccer Vision"), notes.join("\n")); });
  if (!parser.positionalArguments().isEmpty()) {
    if (!window.OpenInput(parser.positionalArguments().first(), !headless_shot) && headless_shot) {
      std::cerr << "soccer-vision: " << window.status_text().toStdString() << "\n";
      return 2;
    }
  } else {
    window.OpenDemo();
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
    QObject::connect(&window, &sv::app::MainWindow::FrameShown, &window, [&window, save, frames_wanted](qint64 n) {
      if (n != frames_wanted) return;
      window.live()->Pause();
      QTimer::singleShot(300, save);  // let the panels' charts catch up
    });
    QTimer::singleShot(120000, &window, [] {
      std::cerr << "soccer-vision: no frame arrived within 120 s\n";
      QApplication::exit(2);
    });
  }
  return QApplication::exec();
}
