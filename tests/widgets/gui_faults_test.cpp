// The GUI under bad files and faulty cameras, driven through its real menus and buttons (offscreen):
// every bad file opened from a menu or a panel gives a message naming it and leaves the tool
// running with its previous state; a save to a place that cannot be written says so and loses
// nothing; a frame source that fails mid-stream, delivers empty frames, changes resolution, hangs,
// or disappears and comes back leaves the GUI running and saying what happened.
#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <fstream>
#include <regex>
#include <thread>

#include "app/gui/main_window.h"
#include "calibration/correspondence_file.h"
#include "tests/support/fault_injecting_source.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/camera/camera_file.h"
#include "vision/geometry/field_file.h"
#include "vision/geometry/robot_config.h"
#include "vision/io/reconnecting_source.h"
#include "vision/pipeline/pipeline_config.h"
#include "widgets/config/config_document.h"
#include "widgets/core/file_dialogs.h"
#include "widgets/live/live_controller.h"
#include "widgets/panels/intrinsics/intrinsics_controller.h"
#include "widgets/panels/intrinsics/intrinsics_panel.h"
#include "widgets/panels/kinematics/kinematics_controller.h"
#include "widgets/panels/kinematics/kinematics_panel.h"
#include "widgets/panels/samples/sample_collector.h"
#include "widgets/panels/samples/samples_panel.h"

namespace sv::app {
namespace {

namespace fs = std::filesystem;
using test::WaitFor;

// The kinds of bad file every "Open…" meets; `nan_text` is a well-formed file of the right kind
// with one number made NaN or infinite (empty where the format has no such field).
struct BadFiles {
  fs::path missing, empty, garbage, directory, nan;
  std::vector<fs::path> All() const {
    std::vector<fs::path> all{missing, empty, garbage, directory};
    if (!nan.empty()) all.push_back(nan);
    return all;
  }
};

BadFiles MakeBadFiles(const test::ScratchDir& dir, const std::string& stem, const std::string& ext, const std::string& nan_text) {
  BadFiles b;
  b.missing = dir / (stem + "_missing" + ext);
  b.empty = dir / (stem + "_empty" + ext);
  test::WriteText(b.empty, "");
  b.garbage = dir / (stem + "_garbage" + ext);
  test::WriteText(b.garbage, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\x01", 17));  // a truncated binary
  b.directory = dir / (stem + "_folder" + ext);
  fs::create_directories(b.directory);
  if (!nan_text.empty()) {
    b.nan = dir / (stem + "_nan" + ext);
    test::WriteText(b.nan, nan_text);
  }
  return b;
}

// Replaces the first number after `key` (a YAML key or a JSON field) with `by`.
std::string WithNumberReplaced(const std::string& text, const std::string& key, const std::string& by) {
  const std::regex number(key + R"(([^0-9+\-.]*)[-+]?[0-9]*\.?[0-9]+(e[-+]?[0-9]+)?)");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, number)) << key << " not found in\n" << text;
  return m.prefix().str() + key + m[1].str() + by + m.suffix().str();
}

class GuiFaultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MainWindow::Options o;
    o.remember = false;
    window_ = std::make_unique<MainWindow>(o);
    window_->resize(1300, 800);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->OpenInput(QString::fromStdString(test::SmallRecording().string()), false, /*playing=*/false));
    ASSERT_TRUE(WaitFor([&] { return live()->current() != nullptr; }));
  }
  void TearDown() override { widgets::SetFileChooserForTesting({}); }

  widgets::LiveController* live() const { return window_->live(); }
  template <typename T>
  T* Named(const char* name) const {
    T* t = window_->findChild<T*>(QString::fromLatin1(name));
    EXPECT_NE(t, nullptr) << name;
    return t;
  }

  // Runs `act` with every file dialog answered by `path`; returns the text of the message box it
  // raised (closed at once), or, when none came up, the window's status line.
  QString Run(const fs::path& path, const std::function<void()>& act) {
    widgets::SetFileChooserForTesting([p = QString::fromStdString(path.string())](const widgets::FileDialogRequest&) { return p; });
    test::MessageBoxAnswerer answerer;
    act();
    WaitFor([] { return false; }, 50);  // let queued messages land
    const QString box_text = answerer.last_text();
    return box_text.isEmpty() ? window_->status_text() : box_text;
  }

  // The tool still runs: the transport still lands on frames of the input it had.
  void ExpectStillRunning(const QString& input) {
    EXPECT_EQ(live()->input().toStdString(), input.toStdString());
    const int64_t at = live()->current()->frame.index;
    live()->Step(at == 0 ? 1 : -1);
    EXPECT_TRUE(WaitFor([&] { return live()->current()->frame.index != at; })) << "the transport still works";
  }

  std::unique_ptr<MainWindow> window_;
  test::ScratchDir dir_;
};

TEST_F(GuiFaultsTest, BadCameraFilesFromTheMenuAreRefusedAndTheCameraIsKept) {
  const auto before = live()->camera();
  const QString input = live()->input();
  std::string text = vision::FormatOpenCvCameraFile(vision::DefaultWideAngleCamera());
  text = WithNumberReplaced(text, "data:", ".nan");
  const BadFiles bad = MakeBadFiles(dir_, "camera", ".yaml", text);
  for (const fs::path& f : bad.All()) {
    SCOPED_TRACE(f.string());
    const QString message = Run(f, [&] { Named<QAction>("open_camera_file")->trigger(); });
    EXPECT_TRUE(message.contains(QString::fromStdString(f.filename().string()))) << message.toStdString();
    EXPECT_EQ(live()->camera().has_value(), before.has_value()) << "the camera is kept";
  }
  ExpectStillRunning(input);
}

TEST_F(GuiFaultsTest, BadConfigsFromTheMenuAreRefusedAndTheConfigIsKept) {
  const std::string before = vision::FormatPipelineConfig(window_->config()->config());
  const QString input = live()->input();
  const std::string text = WithNumberReplaced(vision::FormatPipelineConfig({}), "v_max:", ".inf");
  const BadFiles bad = MakeBadFiles(dir_, "config", ".yaml", text);
  for (const fs::path& f : bad.All()) {
    SCOPED_TRACE(f.string());
    const QString message = Run(f, [&] { Named<QAction>("open_config")->trigger(); });
    EXPECT_TRUE(message.contains(QString::fromStdString(f.filename().string()))) << message.toStdString();
    EXPECT_EQ(vision::FormatPipelineConfig(window_->config()->config()), before) << "the config is kept";
    EXPECT_TRUE(window_->config()->path().isEmpty());
  }
  ExpectStillRunning(input);
}

TEST_F(GuiFaultsTest, BadInputsFromTheMenuAreRefusedAndTheRecordingKeepsRunning) {
  const QString input = live()->input();
  const fs::path empty_folder = dir_ / "no_images";
  fs::create_directories(empty_folder);
  const fs::path not_a_folder = dir_ / "file.txt";
  test::WriteText(not_a_folder, "text");
  for (const fs::path& f : {dir_ / "missing_folder", empty_folder, not_a_folder}) {
    SCOPED_TRACE(f.string());
    const QString message = Run(f, [&] { Named<QAction>("open_folder")->trigger(); });
    EXPECT_TRUE(message.contains(QString::fromStdString(f.filename().string()))) << message.toStdString();
    EXPECT_EQ(live()->input().toStdString(), input.toStdString()) << "the previous input keeps running";
  }
  // A real video cut short after its header: it opens as a container, but no frame decodes.
  const fs::path truncated = dir_ / "video_truncated.avi";
  {
    cv::VideoWriter w(truncated.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, cv::Size(64, 48));
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 10; ++i) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 20, 100, 50)));
  }
  ASSERT_GT(fs::file_size(truncated), 2000u);
  fs::resize_file(truncated, 600);
  std::vector<fs::path> videos = MakeBadFiles(dir_, "video", ".avi", "").All();
  videos.push_back(truncated);
  for (const fs::path& f : videos) {
    SCOPED_TRACE(f.string());
    const QString message = Run(f, [&] { Named<QAction>("open_video")->trigger(); });
    EXPECT_TRUE(message.contains(QString::fromStdString(f.filename().string()))) << message.toStdString();
    EXPECT_EQ(live()->input().toStdString(), input.toStdString());
  }
  ExpectStillRunning(input);
}

TEST_F(GuiFaultsTest, AFolderWithATruncatedImageShowsTheGoodOnesAndNamesTheBadOne) {
  const fs::path folder = dir_ / "images";
  fs::create_directories(folder);
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(40, 140, 40));
  ASSERT_TRUE(cv::imwrite((folder / "a.png").string(), img));
  std::vector<uchar> png;
  cv::imencode(".png", img, png);
  std::ofstream((folder / "b.png").string(), std::ios::binary).write(reinterpret_cast<const char*>(png.data()), 40);
  ASSERT_TRUE(window_->OpenInput(QString::fromStdString(folder.string()), false, /*playing=*/false));
  ASSERT_TRUE(WaitFor([&] { return live()->current() && live()->current()->frame.name.find("a.png") != std::string::npos; }));
  live()->Step(1);
  EXPECT_TRUE(WaitFor([&] { return window_->status_text().contains("b.png"); })) << window_->status_text().toStdString();
  EXPECT_NE(live()->current(), nullptr) << "the good frame is still shown";
}

TEST_F(GuiFaultsTest, ASaveThatCannotBeWrittenSaysSoAndLosesNothing) {
  const fs::path good = dir_ / "pipeline.yaml";
  ASSERT_TRUE(window_->config()->SaveAs(QString::fromStdString(good.string())).isEmpty());
  const std::string on_disk = vision::FormatPipelineConfig(window_->config()->config());
  vision::PipelineConfig edited = window_->config()->config();
  edited.green.h_min += 3;
  window_->config()->Replace(edited, QStringLiteral("test edit"));
  ASSERT_TRUE(window_->config()->modified());
  test::WriteText(dir_ / "blocker", "a file, not a folder");
  const fs::path blocked = dir_ / "blocker" / "pipeline.yaml";
  const QString message = Run(blocked, [&] { Named<QAction>("save_config_as")->trigger(); });
  EXPECT_TRUE(message.contains(QString::fromStdString(blocked.string()))) << message.toStdString();
  EXPECT_TRUE(window_->config()->modified()) << "the edit is not taken for saved";
  EXPECT_EQ(window_->config()->config().green.h_min, edited.green.h_min) << "the edit is kept";
  EXPECT_EQ(window_->config()->path(), QString::fromStdString(good.string()));
  auto still = vision::ReadPipelineConfig(good);
  ASSERT_TRUE(still.ok()) << still.error();
  EXPECT_EQ(vision::FormatPipelineConfig(*still), on_disk) << "the file on disk is untouched";
}


TEST_F(GuiFaultsTest, BadRobotConfigsFieldFilesAndCorrespondencesInTheKinematicsPanelAreRefused) {
  ASSERT_TRUE(window_->ShowPanel("kinematics"));
  auto* panel = static_cast<widgets::KinematicsPanel*>(window_->panel("kinematics"));
  widgets::KinematicsController* k = panel->controller();
  auto* message = Named<QLabel>("kinematics_message");
  const fs::path robot_before = k->robot_path();
  const double field_length = k->field().length_m;
  const size_t samples_before = k->correspondences().size();
  auto message_of = [&](const fs::path& f, const char* button) {
    message->clear();
    const QString box = Run(f, [&] { Named<QPushButton>(button)->click(); });
    return message->text().isEmpty() ? box : message->text();
  };

  const std::string robot_nan = WithNumberReplaced(vision::FormatRobotConfig({}), "torso_height_m:", ".nan");
  for (const fs::path& f : MakeBadFiles(dir_, "robot", ".yaml", robot_nan).All()) {
    SCOPED_TRACE(f.string());
    const QString m = message_of(f, "open_robot_config");
    EXPECT_TRUE(m.contains(QString::fromStdString(f.filename().string()))) << m.toStdString();
    EXPECT_EQ(k->robot_path(), robot_before);
  }
  const std::string field_nan = WithNumberReplaced(vision::FormatFieldFile(k->field()), "length_m:", "-.inf");
  for (const fs::path& f : MakeBadFiles(dir_, "field", ".yaml", field_nan).All()) {
    SCOPED_TRACE(f.string());
    const QString m = message_of(f, "open_field_file");
    EXPECT_TRUE(m.contains(QString::fromStdString(f.filename().string()))) << m.toStdString();
    EXPECT_EQ(k->field().length_m, field_length);
  }
  calibration::CorrespondenceSet set;
  set.camera = "camera.yaml";
  set.samples.push_back({});
  set.samples.back().head_yaw_rad = 0.0;
  set.samples.back().head_pitch_rad = 0.5;
  set.samples.back().pixel = {320.5, 240.25};
  const std::string samples_inf = WithNumberReplaced(calibration::FormatCorrespondences(set), "\"head_pitch\":", "1e999");
  for (const fs::path& f : MakeBadFiles(dir_, "samples", ".json", samples_inf).All()) {
    SCOPED_TRACE(f.string());
    const QString m = message_of(f, "import_correspondences");
    EXPECT_TRUE(m.contains(QString::fromStdString(f.filename().string()))) << m.toStdString();
    EXPECT_EQ(k->correspondences().size(), samples_before);
  }
  ExpectStillRunning(live()->input());
}

TEST_F(GuiFaultsTest, ABadSampleSetAndABadBoardFolderAreRefusedAndTheOpenOnesKept) {
  ASSERT_TRUE(window_->ShowPanel("samples"));
  auto* samples = static_cast<widgets::SamplesPanel*>(window_->panel("samples"));
  const fs::path good_set = dir_ / "set";
  fs::create_directories(good_set);
  ASSERT_TRUE(samples->OpenSet(QString::fromStdString(good_set.string())).isEmpty());
  const QString folder_before = samples->collector()->folder();
  const fs::path bad_set = dir_ / "bad_set";
  fs::create_directories(bad_set);
  test::WriteText(bad_set / "index.json", "{\"format\": \"soccer-vision-samples\", \"version\": 1, \"samples\": [{\"id\": ");
  const fs::path file_not_folder = dir_ / "set_file";
  test::WriteText(file_not_folder, "x");
  for (const fs::path& f : {bad_set, file_not_folder}) {
    SCOPED_TRACE(f.string());
    const QString m = Run(f, [&] { Named<QPushButton>("open_sample_set")->click(); });
    EXPECT_TRUE(m.contains(QString::fromStdString(f.filename().string()))) << m.toStdString();
    EXPECT_EQ(samples->collector()->folder(), folder_before) << "the open set stays open";
  }

  ASSERT_TRUE(window_->ShowPanel("intrinsics"));
  auto* intrinsics = static_cast<widgets::IntrinsicsPanel*>(window_->panel("intrinsics"));
  const size_t views_before = intrinsics->controller()->views().size();
  const fs::path no_images = dir_ / "no_board_images";
  fs::create_directories(no_images);
  for (const fs::path& f : {no_images, dir_ / "missing_board_folder"}) {
    SCOPED_TRACE(f.string());
    const QString m = Run(f, [&] { Named<QPushButton>("open_board_images")->click(); });
    EXPECT_TRUE(m.contains(QString::fromStdString(f.filename().string()))) << m.toStdString();
    EXPECT_EQ(intrinsics->controller()->views().size(), views_before);
  }
  ExpectStillRunning(live()->input());
}

// Opens a fault-injecting camera in the window and returns the connection states it went through
// until `until` holds (or 10 s passed).
class SourceFaultsTest : public GuiFaultsTest {
 protected:
  void OpenCamera(std::unique_ptr<vision::FrameSource> source) {
    vision::OpenedInput in;
    in.kind = vision::InputKind::kCamera;
    in.device = "/dev/video-test";
    in.source = std::move(source);
    QObject::connect(live(), &widgets::LiveController::StatusChanged, window_.get(), [this] {
      const auto c = live()->status().connection;
      if (states_.empty() || states_.back() != c) states_.push_back(c);
    });
    live()->OpenSource(std::move(in), QStringLiteral("camera:test"));
  }
  // The window's event loop still turns: a 2 ms timer's longest gap while waiting 300 ms.
  double LongestStallMs() {
    test::StallProbe probe;
    probe.Start();
    WaitFor([] { return false; }, 300);
    probe.Stop();
    return probe.longest_ms();
  }
  std::vector<widgets::LiveStatus::Connection> states_;
  int serial_ = 0;
};

TEST_F(SourceFaultsTest, ACameraThatFailsMidStreamIsReportedAndAnotherInputOpens) {
  test::FaultPlan plan;
  plan.size = {64, 48};
  plan.frames_before_disconnect = 5;
  OpenCamera(std::make_unique<test::FaultInjectingSource>(plan, &serial_));
  ASSERT_TRUE(WaitFor([&] { return live()->status().connection == widgets::LiveStatus::Connection::kFailed; }));
  EXPECT_TRUE(window_->status_text().contains("injected disconnect")) << window_->status_text().toStdString();
  EXPECT_EQ(live()->current()->frame.bgr.cols, 64) << "the last frame stays shown";
  SV_EXPECT_STALL_LT(LongestStallMs(), 50.0);
  ASSERT_TRUE(window_->OpenInput(QString::fromStdString(test::SmallRecording().string()), false, false));
  ASSERT_TRUE(WaitFor([&] { return live()->current() && live()->current()->frame.bgr.cols != 64; }));
}

TEST_F(SourceFaultsTest, EmptyFramesAreRefusedWithTheReasonAndTheFramesAfterThemShown) {
  test::FaultPlan plan;
  plan.size = {64, 48};
  plan.empty_frame_every = 3;
  OpenCamera(std::make_unique<test::FaultInjectingSource>(plan, &serial_));
  bool refused = false, shown_after = false;
  ASSERT_TRUE(WaitFor([&] {
    const auto f = live()->current();
    if (f && !f->refused.empty()) refused = true;
    if (f && refused && f->refused.empty() && !f->frame.bgr.empty()) shown_after = true;
    return refused && shown_after;
  }));
  SV_EXPECT_STALL_LT(LongestStallMs(), 50.0);
}

TEST_F(SourceFaultsTest, AChangeOfResolutionMidStreamIsFollowed) {
  test::FaultPlan plan;
  plan.size = {64, 48};
  plan.frames_before_resize = 4;
  plan.size_after_resize = {96, 72};
  OpenCamera(std::make_unique<test::FaultInjectingSource>(plan, &serial_));
  ASSERT_TRUE(WaitFor([&] {
    const auto f = live()->current();
    return f && f->frame.bgr.cols == 96 && f->refused.empty() && f->camera && f->camera->width() == 96 && f->camera->height() == 72;
  }));
  EXPECT_EQ(live()->status().connection, widgets::LiveStatus::Connection::kConnected);
  SV_EXPECT_STALL_LT(LongestStallMs(), 50.0);
}

TEST_F(SourceFaultsTest, ACameraThatDisappearsAndComesBackIsFollowedAndSaidSo) {
  vision::ReconnectPolicy policy;
  policy.initial_delay = std::chrono::milliseconds(20);
  policy.max_delay = std::chrono::milliseconds(40);
  int opens = 0;
  auto source = std::make_unique<vision::ReconnectingSource>(
      [&]() -> vision::Result<std::unique_ptr<vision::FrameSource>> {
        ++opens;
        if (opens == 2 || opens == 3) return vision::Error("/dev/video-test: no such device");  // unplugged
        test::FaultPlan plan;
        plan.size = {64, 48};
        plan.frames_before_disconnect = opens == 1 ? 5 : -1;
        return std::unique_ptr<vision::FrameSource>(std::make_unique<test::FaultInjectingSource>(plan, &serial_));
      },
      "camera /dev/video-test", policy);
  OpenCamera(std::move(source));
  using C = widgets::LiveStatus::Connection;
  ASSERT_TRUE(WaitFor([&] { return std::count(states_.begin(), states_.end(), C::kConnected) >= 2; }));
  const auto reconnecting = std::find(states_.begin(), states_.end(), C::kReconnecting);
  ASSERT_NE(reconnecting, states_.end()) << "the GUI said it was reconnecting";
  EXPECT_NE(std::find(reconnecting, states_.end(), C::kConnected), states_.end()) << "and then that it was back";
  const int64_t shown = live()->frames_shown();
  EXPECT_TRUE(WaitFor([&] { return live()->frames_shown() > shown + 3; })) << "frames flow again";
  SV_EXPECT_STALL_LT(LongestStallMs(), 50.0);
}

// A camera whose read hangs for seconds (a driver stuck in a syscall): the GUI does not wait for
// it, and another input opens at once.
class HangingSource : public vision::FrameSource {
 public:
  vision::ReadResult Read(vision::Frame& f) override {
    if (reads_++ > 0) std::this_thread::sleep_for(std::chrono::seconds(3));
    f.bgr = cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 120, 0));
    f.name = "hang#" + std::to_string(reads_);
    return {vision::ReadStatus::kFrame, "", {}};
  }
  std::string Describe() const override { return "hanging source"; }

 private:
  int reads_ = 0;
};

TEST_F(SourceFaultsTest, AHangingCameraNeitherFreezesTheWindowNorBlocksTheNextInput) {
  OpenCamera(std::make_unique<HangingSource>());
  ASSERT_TRUE(WaitFor([&] { return live()->current() && live()->current()->frame.name == "hang#1"; }));
  SV_EXPECT_STALL_LT(LongestStallMs(), 50.0);
  QElapsedTimer t;
  t.start();
  ASSERT_TRUE(window_->OpenInput(QString::fromStdString(test::SmallRecording().string()), false, false));
  EXPECT_LT(t.elapsed(), 500) << "opening another input does not wait for the hung read";
  ASSERT_TRUE(WaitFor([&] { return live()->current() && live()->current()->frame.name != "hang#1"; }));
}

}  // namespace
}  // namespace sv::app
