#include "widgets/panels/intrinsics/intrinsics_controller.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QUndoCommand>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "calibration/board_pattern.h"
#include "vision/camera/camera_file.h"
#include "vision/io/file_sources.h"

namespace sv::widgets {
namespace {

namespace fs = std::filesystem;

// OpenCV's drawChessboardCorners row colours (BGR), so a user sees the order of the points.
const cv::Scalar kRowColours[] = {cv::Scalar(0, 0, 255),   cv::Scalar(0, 128, 255), cv::Scalar(0, 200, 200),
                                  cv::Scalar(0, 255, 0),   cv::Scalar(200, 200, 0), cv::Scalar(255, 0, 0),
                                  cv::Scalar(255, 0, 255)};
const cv::Scalar kOutlineColour(0, 255, 255), kMissColour(60, 60, 230);

cv::Mat ToGrey(const cv::Mat& image) {
  if (image.channels() == 1) return image.clone();
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

// A view's thumbnail: its image with its points, kThumbPx wide.
QImage Thumbnail(const cv::Mat& grey, const calibration::BoardView& view, const calibration::BoardSpec& board) {
  if (grey.empty()) return {};
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  const int cols = std::max(1, board.point_grid().width);
  const int radius = std::max(2, grey.cols / 160);
  for (size_t i = 0; i < view.corners.size(); ++i)
    cv::circle(bgr, view.corners[i], radius, kRowColours[static_cast<size_t>(view.ids[i] / cols) % std::size(kRowColours)], -1);
  const double s = static_cast<double>(IntrinsicsController::kThumbPx) / bgr.cols;
  cv::Mat small;
  cv::resize(bgr, small, cv::Size(), s, s, cv::INTER_AREA);
  cv::cvtColor(small, small, cv::COLOR_BGR2RGB);
  return QImage(small.data, small.cols, small.rows, static_cast<qsizetype>(small.step), QImage::Format_RGB888).copy();
}

// A round top for a colour scale: 1, 2 or 5 times a power of ten, at least v.
double NiceCeil(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1.0 - 1e-9)) return m * p;
  return 10.0 * p;
}

// The uncertainty grid as a heat map of the whole image, bilinear between the grid's nodes; the
// scale: the 95th percentile of the defined nodes, rounded up (higher values saturate).
QImage UncertaintyHeat(const calibration::ProjectionUncertainty& u, cv::Size image, double* scale_px) {
  *scale_px = 0.0;
  if (u.columns < 1 || u.rows < 1 || image.width < 1 || image.height < 1 || u.sigma_px.empty()) return {};
  std::vector<float> defined;
  for (const float s : u.sigma_px)
    if (std::isfinite(s)) defined.push_back(s);
  if (defined.empty()) return {};
  const size_t k = std::min(defined.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(defined.size())));
  std::nth_element(defined.begin(), defined.begin() + static_cast<std::ptrdiff_t>(k), defined.end());
  const double scale = NiceCeil(std::max(1e-3, static_cast<double>(defined[k])));
  *scale_px = scale;
  const double shrink = std::min(1.0, static_cast<double>(IntrinsicsController::kHeatMaxPx) / image.width);
  const int w = std::max(1, static_cast<int>(std::lround(image.width * shrink)));
  const int h = std::max(1, static_cast<int>(std::lround(image.height * shrink)));
  QImage heat(w, h, QImage::Format_ARGB32);
  // The node below-left of an image coordinate and the fraction towards the next one.
  auto locate = [&](double x, int nodes, int extent, int* i0, double* f) {
    const double last = std::min((nodes - 1) * u.step_px, extent - 1);
    x = std::clamp(x, 0.0, last);
    int i = nodes < 2 ? 0 : std::min(static_cast<int>(x / u.step_px), nodes - 2);
    const double a = std::min(i * u.step_px, extent - 1), b = nodes < 2 ? a : std::min((i + 1) * u.step_px, extent - 1);
    *i0 = i;
    *f = b > a ? std::clamp((x - a) / (b - a), 0.0, 1.0) : 0.0;
  };
  for (int y = 0; y < h; ++y) {
    auto* line = reinterpret_cast<QRgb*>(heat.scanLine(y));
    int r0 = 0;
    double fy = 0.0;
    locate((y + 0.5) / shrink - 0.5, u.rows, image.height, &r0, &fy);
    const int r1 = std::min(r0 + 1, u.rows - 1);
    for (int x = 0; x < w; ++x) {
      int c0 = 0;
      double fx = 0.0;
      locate((x + 0.5) / shrink - 0.5, u.columns, image.width, &c0, &fx);
      const int c1 = std::min(c0 + 1, u.columns - 1);
      const double wts[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
      const float vals[4] = {u.At(c0, r0), u.At(c1, r0), u.At(c0, r1), u.At(c1, r1)};
      double sum = 0.0, weight = 0.0;
      for (int q = 0; q < 4; ++q)
        if (std::isfinite(vals[q])) {
          sum += wts[q] * vals[q];
          weight += wts[q];
        }
      line[x] = weight > 1e-9 ? IntrinsicsController::HeatColour(sum / weight, scale) : qRgba(0, 0, 0, 0);
    }
  }
  return heat;
}

calibration::RejectedView Rejected(const calibration::ViewDetection& d, std::string name) {
  return {std::move(name), d.status, d.why};
}

}  // namespace

// One undo step: the board and the views before and after.
class IntrinsicsController::StateCommand : public QUndoCommand {
 public:
  StateCommand(IntrinsicsController* c, State before, State after, const QString& text)
      : QUndoCommand(text), c_(c), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { c_->Apply(before_); }
  void redo() override { c_->Apply(after_); }

 private:
  IntrinsicsController* c_;
  State before_, after_;
};

struct IntrinsicsController::LoadOutcome {
  struct Found {
    calibration::BoardView view;
    cv::Mat grey;
    QImage thumbnail;
    int64_t index = 0;
  };
  std::vector<Found> found;
  std::vector<calibration::RejectedView> rejected;
  bool cancelled = false;
  calibration::BoardSpec board;
  QString input;
  int files = 0;
};

struct IntrinsicsController::CalibrationOutcome {
  std::optional<vision::Result<calibration::IntrinsicCalibration>> result;
  std::optional<calibration::CameraDifference> difference;
  std::vector<int> input_ids;
  std::vector<std::string> input_names;
  double seconds = 0.0;
  QImage heat;
  double heat_scale_px = 0.0;
};

IntrinsicsController::IntrinsicsController(LiveController* live, QObject* parent) : QObject(parent), live_(live) {
  board_ = options_.board;
  connect(&load_job_, &BackgroundJob::Progress, this, &IntrinsicsController::LoadProgress);
  connect(&load_job_, &BackgroundJob::Finished, this, &IntrinsicsController::OnLoaded);
  connect(&calibration_job_, &BackgroundJob::Progress, this, &IntrinsicsController::CalibrationProgress);
  connect(&calibration_job_, &BackgroundJob::Finished, this, &IntrinsicsController::OnCalibrated);
  connect(&detector_, &LiveBoardDetector::Detected, this, &IntrinsicsController::OnDetected);
  if (live_) connect(live_, &LiveController::FrameChanged, this, &IntrinsicsController::OnFrame);
  clock_.start();
}

IntrinsicsController::~IntrinsicsController() {
  // The jobs' destructors cancel and join; their Finished must not reach a half-destroyed this.
  load_job_.disconnect(this);
  calibration_job_.disconnect(this);
  detector_.disconnect(this);
}

// ---- board and views ----

QString IntrinsicsController::SetBoard(const calibration::BoardSpec& board) {
  std::string why;
  if (!board.Check(&why)) return tr("Not a valid board: %1").arg(QString::fromStdString(why));
  if (board.Name() == board_.Name() && board.square_size_m == board_.square_size_m &&
      board.marker_size_m == board_.marker_size_m && board.dictionary == board_.dictionary)
    return {};
  if (views_.empty()) {
    // Nothing captured: a change of the board is no edit to undo.
    board_ = board;
    options_.board = board;
    emit BoardChanged();
    return {};
  }
  Push(State{board, {}}, tr("board changed to %1").arg(QString::fromStdString(board.Name())));
  return {};
}

const CapturedView* IntrinsicsController::Find(int id) const {
  for (const auto& v : views_)
    if (v->id == id) return v.get();
  return nullptr;
}

int IntrinsicsController::IndexOf(int id) const {
  for (size_t i = 0; i < views_.size(); ++i)
    if (views_[i]->id == id) return static_cast<int>(i);
  return -1;
}

std::optional<cv::Size> IntrinsicsController::image_size() const {
  if (views_.empty()) return std::nullopt;
  return views_.front()->view.image_size;
}

void IntrinsicsController::Apply(const State& state) {
  const bool board_changed = state.board.Name() != board_.Name() || state.board.square_size_m != board_.square_size_m ||
                             state.board.marker_size_m != board_.marker_size_m || state.board.dictionary != board_.dictionary;
  board_ = state.board;
  options_.board = state.board;
  views_ = state.views;
  std::vector<calibration::BoardView> bv;
  bv.reserve(views_.size());
  for (const auto& v : views_) bv.push_back(v->view);
  coverage_ = bv.empty() ? calibration::Coverage{} : calibration::ComputeCoverage(bv, board_, options_.coverage);
  if (board_changed) emit BoardChanged();
  emit ViewsChanged();
}

void IntrinsicsController::Push(State next, const QString& text) {
  undo_.push(new StateCommand(this, State{board_, views_}, std::move(next), text));
}

void IntrinsicsController::Remove(const std::vector<int>& ids) {
  const std::set<int> drop(ids.begin(), ids.end());
  std::vector<CapturedViewPtr> next;
  for (const auto& v : views_)
    if (!drop.count(v->id)) next.push_back(v);
  const int dropped = static_cast<int>(views_.size() - next.size());
  if (dropped == 0) return;
  Push(State{board_, std::move(next)}, tr("%n view(s) deleted", nullptr, dropped));
}

void IntrinsicsController::Clear() {
  if (views_.empty()) return;
  Push(State{board_, {}}, tr("all views deleted"));
}

std::string IntrinsicsController::UniqueName(const std::string& name, const std::vector<CapturedViewPtr>& more) const {
  auto taken = [&](const std::string& n) {
    for (const auto* list : {&views_, &more})
      for (const auto& v : *list)
        if (v->view.name == n) return true;
    return false;
  };
  if (!taken(name)) return name;
  for (int k = 2;; ++k) {
    const std::string n = name + " (" + std::to_string(k) + ")";
    if (!taken(n)) return n;
  }
}

CapturedViewPtr IntrinsicsController::MakeView(calibration::BoardView view, cv::Mat grey, QString input,
                                               std::optional<int64_t> frame_index) {
  auto v = std::make_shared<CapturedView>();
  v->id = next_id_++;
  v->thumbnail = Thumbnail(grey, view, board_);
  v->view = std::move(view);
  v->grey = std::move(grey);
  v->input = std::move(input);
  v->frame_index = frame_index;
  return v;
}

// ---- loading ----

QString IntrinsicsController::LoadFolder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return tr("%1 is not a folder").arg(QString::fromStdString(folder.string()));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && vision::IsImageFile(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return vision::NaturalLess(a.filename().string(), b.filename().string());
  });
  if (files.empty()) return tr("No images in %1").arg(QString::fromStdString(folder.string()));
  return LoadFiles(files, QString::fromStdString(folder.string()));
}

QString IntrinsicsController::LoadFiles(const std::vector<fs::path>& files, const QString& input) {
  if (load_job_.running()) return tr("Images are being loaded already");
  if (files.empty()) return tr("No images given");
  std::string why;
  if (!board_.Check(&why)) return tr("Not a valid board: %1").arg(QString::fromStdString(why));
  auto outcome = std::make_shared<LoadOutcome>();
  outcome->board = board_;
  outcome->input = input;
  outcome->files = static_cast<int>(files.size());
  load_outcome_ = outcome;
  const calibration::DetectionOptions detection = options_.detection;  // thorough: these are files
  const std::optional<cv::Size> size = image_size();
  const std::optional<vision::CameraModel> lens =
      result_ ? std::optional<vision::CameraModel>(result_->calibration.camera) : std::nullopt;
  load_job_.Start([outcome, files, detection, size, lens](const calibration::JobCallbacks& cb, const auto&) {
    const calibration::BoardPattern pattern(outcome->board);
    std::optional<cv::Size> expected = size;
    for (size_t i = 0; i < files.size(); ++i) {
      if (cb.Cancelled()) {
        outcome->cancelled = true;
        return;
      }
      cb.Report(static_cast<double>(i) / static_cast<double>(files.size()), files[i].filename().string());
      cv::Mat grey;
      const vision::CameraModel* l = lens && expected && lens->image_size() == *expected ? &*lens : nullptr;
      calibration::ViewDetection d = calibration::DetectBoardFile(files[i], pattern, detection, expected, l, &grey);
      const std::string name = files[i].filename().string();
      if (d.status != calibration::ViewStatus::kUnreadable && d.status != calibration::ViewStatus::kWrongSize && !expected)
        expected = d.view.image_size;
      if (!d.found()) {
        outcome->rejected.push_back(Rejected(d, name));
        continue;
      }
      d.view.name = name;
      LoadOutcome::Found f;
      f.thumbnail = Thumbnail(grey, d.view, outcome->board);
      f.view = std::move(d.view);
      f.grey = std::move(grey);
      f.index = static_cast<int64_t>(i);
      outcome->found.push_back(std::move(f));
    }
    cb.Report(1.0, "done");
  });
  return {};
}

void IntrinsicsController::OnLoaded() {
  const std::shared_ptr<LoadOutcome> o = load_outcome_;
  load_outcome_.reset();
  if (!o) return;
  if (!load_job_.failure().isEmpty()) {
    emit Message(tr("Loading the images failed: %1").arg(load_job_.failure()), true);
    emit LoadFinished(load_job_.failure());
    return;
  }
  if (o->cancelled) {
    emit LoadFinished(tr("Loading cancelled; no view was added."));
    return;
  }
  load_rejected_ = o->rejected;
  const bool same_board = o->board.Name() == board_.Name() && o->board.square_size_m == board_.square_size_m;
  if (!same_board) {
    emit LoadFinished(tr("The board changed while the images were loaded; load them again."));
    return;
  }
  std::vector<CapturedViewPtr> added;
  for (auto& f : o->found) {
    auto v = std::make_shared<CapturedView>();
    v->id = next_id_++;
    v->view = std::move(f.view);
    v->view.name = UniqueName(v->view.name, added);
    v->grey = std::move(f.grey);
    v->thumbnail = std::move(f.thumbnail);
    v->input = o->input;
    v->frame_index = f.index;
    added.push_back(std::move(v));
  }
  if (!added.empty()) {
    std::vector<CapturedViewPtr> next = views_;
    next.insert(next.end(), added.begin(), added.end());
    Push(State{board_, std::move(next)}, tr("%n view(s) loaded", nullptr, static_cast<int>(added.size())));
  }
  QString summary = tr("%1 of %2 images show the board: %3 views added.").arg(added.size()).arg(o->files).arg(added.size());
  if (!o->rejected.empty()) {
    QStringList names;
    for (const auto& r : o->rejected) names << QString::fromStdString(r.name + ": " + r.why);
    summary += QLatin1Char(' ') + tr("Not used: %1").arg(names.join(QStringLiteral("; ")));
  }
  emit LoadFinished(summary);
  if (!added.empty()) emit Captured(static_cast<int>(views_.size()));
}

// ---- live detection and capture ----

void IntrinsicsController::SetLiveDetection(bool on) {
  live_detection_ = on;
  if (on) OnFrame();
}

void IntrinsicsController::OnFrame() {
  if (!live_detection_ || !live_) return;
  const auto f = live_->current();
  if (!f || f->frame.bgr.empty()) return;
  calibration::DetectionOptions o = options_.detection;
  o.thorough = false;  // a live frame without a board must not take a second
  std::optional<vision::CameraModel> lens;
  if (result_) lens = result_->calibration.camera;
  detector_.Submit(f, board_, o, std::move(lens));
}

void IntrinsicsController::SetAutoCapture(bool on) {
  if (on == auto_capture_on_) return;
  auto_capture_on_ = on;
  auto_capture_.Reset();
  auto_last_frame_.reset();
  emit AutoCaptureJudged();
}

void IntrinsicsController::OnDetected() {
  const auto latest = detector_.latest();
  JudgeAutoCapture(latest);
  // A pending capture takes the first detection of the frame it was asked on or a later one.
  if (capture_pending_ && latest && latest->frame && latest->frame->sequence >= capture_sequence_) {
    capture_pending_ = false;
    if (const auto& b = latest) {
      const QString why = CaptureFrom(*b);
      if (!why.isEmpty()) emit Message(why, true);
    }
  }
  emit LiveBoardChanged();
}

void IntrinsicsController::JudgeAutoCapture(const std::shared_ptr<const LiveBoard>& b) {
  if (!auto_capture_on_ || !live_detection_ || capture_pending_ || !b || !b->frame) return;
  // Each frame once: a frame detected again (a capture, a config change) is no new moment.
  if (b->frame == auto_last_frame_ || b->frame->reprocessed) return;
  auto_last_frame_ = b->frame;
  const bool ours = b->board.Name() == board_.Name() && b->detection.found();
  const std::optional<cv::Size> size = image_size();
  const bool fits = !size || *size == b->detection.view.image_size;
  const double t = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  const AutoCaptureDecision d = auto_capture_.Observe(ours && fits ? &b->detection.view : nullptr, t, board_, coverage_);
  if (d.capture()) {
    const QString why = CaptureFrom(*b);
    if (why.isEmpty()) ++auto_captures_;
    else emit Message(why, true);
  }
  emit AutoCaptureJudged();
}

QString IntrinsicsController::Capture() {
  if (!live_) return tr("No live view");
  const auto f = live_->current();
  if (!f || f->frame.bgr.empty()) return tr("No frame to capture: open a camera, a recording or a folder of images.");
  const auto b = detector_.latest();
  if (b && b->frame && b->frame->sequence == f->sequence && b->board.Name() == board_.Name()) return CaptureFrom(*b);
  // Its detection is not there yet: the capture takes it when it comes.
  capture_pending_ = true;
  capture_sequence_ = f->sequence;
  calibration::DetectionOptions o = options_.detection;
  o.thorough = false;
  std::optional<vision::CameraModel> lens;
  if (result_) lens = result_->calibration.camera;
  detector_.Submit(f, board_, o, std::move(lens));
  return {};
}

QString IntrinsicsController::CaptureFrom(const LiveBoard& b) {
  if (!b.detection.found())
    return tr("No %1 board in this frame: %2").arg(QString::fromStdString(board_.Name()), QString::fromStdString(b.detection.why));
  if (b.board.Name() != board_.Name()) return tr("The board changed; capture again.");
  const std::optional<cv::Size> size = image_size();
  if (size && *size != b.detection.view.image_size)
    return tr("This frame is %1x%2 px, the captured views %3x%4: one calibration is of one image size.")
        .arg(b.detection.view.image_size.width)
        .arg(b.detection.view.image_size.height)
        .arg(size->width)
        .arg(size->height);
  calibration::BoardView view = b.detection.view;
  const std::string base = b.frame->frame.name.empty() ? "frame " + std::to_string(b.frame->frame.index) : b.frame->frame.name;
  view.name = UniqueName(base);
  const QString input = live_ ? live_->input() : QString();
  std::optional<int64_t> index;
  if (b.frame->frame_count) index = b.frame->frame.index;
  CapturedViewPtr v = MakeView(std::move(view), ToGrey(b.frame->frame.bgr), input, index);
  std::vector<CapturedViewPtr> next = views_;
  next.push_back(std::move(v));
  Push(State{board_, std::move(next)}, tr("view captured"));
  emit Captured(static_cast<int>(views_.size()));
  return {};
}

QRgb IntrinsicsController::HeatColour(double sigma_px, double scale_px) {
  // Blue (0) through cyan, green and yellow to red (the top of the scale and above).
  const double t = std::clamp(scale_px > 0.0 ? sigma_px / scale_px : 1.0, 0.0, 1.0);
  static const double stops[5][3] = {{40, 60, 255}, {0, 200, 255}, {0, 220, 60}, {255, 230, 0}, {255, 30, 0}};
  const double at = t * 4.0;
  const int i = std::min(3, static_cast<int>(at));
  const double f = at - i;
  auto mix = [&](int ch) { return static_cast<int>(std::lround(stops[i][ch] + f * (stops[i + 1][ch] - stops[i][ch]))); };
  return qRgba(mix(0), mix(1), mix(2), static_cast<int>(std::lround(90 + 70 * t)));
}

std::vector<vision::OverlayShape> IntrinsicsController::ResidualArrows(cv::Size frame) const {
  std::vector<vision::OverlayShape> shapes;
  if (!result_) return shapes;
  const calibration::IntrinsicCalibration& rc = result_->calibration;
  if (rc.camera.image_size() != frame) return shapes;
  const cv::Scalar colour(60, 60, 255);
  for (size_t i = 0; i < rc.residuals_px.size() && i < rc.views.size(); ++i)
    for (size_t k = 0; k < rc.residuals_px[i].size() && k < rc.views[i].corners.size(); ++k) {
      const Eigen::Vector2d a(rc.views[i].corners[k].x, rc.views[i].corners[k].y);
      const Eigen::Vector2d d = -kResidualScale * Eigen::Vector2d(rc.residuals_px[i][k].x, rc.residuals_px[i][k].y);
      vision::OverlayShape s;
      s.layer = vision::OverlayLayer::kLines;
      s.bgr = colour;
      s.thickness = 1;
      const double len = d.norm();
      if (len < 1.0) {  // too short for an arrow: a dot
        s.kind = vision::OverlayShape::Kind::kDisc;
        s.points = {a};
        s.radius_px = 0.5;
        shapes.push_back(std::move(s));
        continue;
      }
      // The shaft and its head as one open polyline: a, tip, one barb, tip, the other barb.
      const Eigen::Vector2d tip = a + d, u = d / len, n(-u.y(), u.x());
      const double head = std::min(4.0, 0.4 * len);
      s.kind = vision::OverlayShape::Kind::kPolyline;
      s.points = {a, tip, tip - head * u + 0.5 * head * n, tip, tip - head * u - 0.5 * head * n};
      shapes.push_back(std::move(s));
    }
  return shapes;
}

std::vector<vision::OverlayShape> IntrinsicsController::Overlay(const LiveFrame& f) const {
  std::vector<vision::OverlayShape> shapes;
  if (show_residuals_) shapes = ResidualArrows(f.frame.bgr.size());
  const auto b = detector_.latest();
  if (!b || !b->frame || b->frame->frame.bgr.size() != f.frame.bgr.size()) return shapes;
  using K = vision::OverlayShape::Kind;
  auto shape = [](K kind, std::vector<Eigen::Vector2d> points, cv::Scalar bgr, int thickness) {
    vision::OverlayShape s;
    s.kind = kind;
    s.layer = vision::OverlayLayer::kLines;
    s.points = std::move(points);
    s.bgr = bgr;
    s.thickness = thickness;
    return s;
  };
  auto px = [](const cv::Point2f& p) { return Eigen::Vector2d(p.x, p.y); };
  const calibration::ViewDetection& d = b->detection;
  for (const auto& m : d.markers) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : m) pts.push_back(px(p));
    shapes.push_back(shape(K::kPolygon, std::move(pts), d.found() ? cv::Scalar(255, 160, 0) : kMissColour, 1));
  }
  if (!d.found()) {
    vision::OverlayShape s = shape(K::kLabel, {Eigen::Vector2d(8, 20)}, kMissColour, 1);
    s.text = "no board";
    shapes.push_back(std::move(s));
    return shapes;
  }
  const int cols = std::max(1, b->board.point_grid().width);
  // The outline: the four outer points of the grid (or of the part seen).
  if (const auto outer = calibration::OutsideCorners(d.view, b->board)) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : *outer) pts.emplace_back(p.x, p.y);
    shapes.push_back(shape(K::kPolygon, std::move(pts), kOutlineColour, 2));
  }
  // The order: each row's points joined in their colour, rows joined to the next as OpenCV draws.
  const auto& c = d.view.corners;
  const auto& ids = d.view.ids;
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const bool same_row = ids[i] / cols == ids[i + 1] / cols && ids[i + 1] == ids[i] + 1;
    const bool next_row = ids[i + 1] / cols == ids[i] / cols + 1 && d.view.complete(b->board);
    if (!same_row && !next_row) continue;
    const cv::Scalar colour = kRowColours[static_cast<size_t>(ids[i] / cols) % std::size(kRowColours)];
    shapes.push_back(shape(K::kSegment, {px(c[i]), px(c[i + 1])}, colour, 1));
  }
  for (size_t i = 0; i < c.size(); ++i) {
    vision::OverlayShape s = shape(K::kCircle, {px(c[i])}, kRowColours[static_cast<size_t>(ids[i] / cols) % std::size(kRowColours)], 1);
    s.radius_px = 3;
    shapes.push_back(std::move(s));
  }
  if (!c.empty()) {
    vision::OverlayShape first = shape(K::kDisc, {px(c.front())}, kRowColours[0], 1);
    first.radius_px = 5;
    shapes.push_back(std::move(first));
    vision::OverlayShape label = shape(K::kLabel, {px(c.front())}, cv::Scalar(255, 255, 255), 1);
    label.text = std::to_string(ids.front());
    shapes.push_back(std::move(label));
  }
  return shapes;
}

// ---- coverage ----

QStringList IntrinsicsController::CoverageHints() const {
  QStringList hints;
  if (views_.empty()) {
    hints << tr("Hold the board in front of the camera and capture views (C), or open a folder of images.");
    return hints;
  }
  const calibration::Coverage& c = coverage_;
  // The image in nine parts: which of them no corner reached yet.
  std::set<std::pair<int, int>> empty_parts;
  for (const cv::Point& cell : c.EmptyCells())
    empty_parts.insert({cell.x * 3 / std::max(1, c.grid_columns), cell.y * 3 / std::max(1, c.grid_rows)});
  const QString parts[3][3] = {{tr("top-left corner"), tr("top edge"), tr("top-right corner")},
                               {tr("left edge"), tr("centre"), tr("right edge")},
                               {tr("bottom-left corner"), tr("bottom edge"), tr("bottom-right corner")}};
  for (const auto& [col, row] : empty_parts)
    hints << tr("The %1 of the image has no corner yet: hold the board there.").arg(parts[row][col]);
  if (c.x_progress < 1.0) hints << tr("Move the board further to the left and right.");
  if (c.y_progress < 1.0) hints << tr("Move the board further up and down.");
  if (c.size_progress < 1.0) hints << tr("Bring the board closer to the camera, and hold it farther away.");
  if (c.skew_progress < 1.0) hints << tr("Tilt the board more, to the sides and up and down.");
  if (static_cast<int>(views_.size()) < options_.min_views)
    hints << tr("Capture at least %1 views to calibrate.").arg(options_.min_views);
  if (hints.empty()) hints << tr("The views cover the image well: calibrate.");
  return hints;
}

// ---- calibration ----

QString IntrinsicsController::Calibrate() {
  if (calibration_job_.running()) return tr("A calibration is running");
  if (static_cast<int>(views_.size()) < options_.min_views)
    return tr("Capture at least %1 views first (%2 now)").arg(options_.min_views).arg(views_.size());
  calibration::IntrinsicOptions o = options_;
  o.board = board_;
  if (o.model == calibration::IntrinsicModel::kFisheye) {
    o.fix_aspect_ratio = false;
    o.zero_tangential = false;
  }
  std::string why;
  if (!o.Check(&why)) return tr("The options are not valid: %1").arg(QString::fromStdString(why));
  auto outcome = std::make_shared<CalibrationOutcome>();
  std::vector<calibration::BoardView> views;
  std::vector<cv::Mat> images;
  for (const auto& v : views_) {
    views.push_back(v->view);
    outcome->input_ids.push_back(v->id);
    outcome->input_names.push_back(v->view.name);
    if (board_.kind == calibration::BoardKind::kCharuco) images.push_back(v->grey);
  }
  if (!images.empty() && images.size() != views.size()) images.clear();
  std::optional<vision::CameraModel> reference;
  if (live_ && live_->camera()) reference = *live_->camera();
  calibration_outcome_ = outcome;
  calibration_job_.Start([outcome, views = std::move(views), images = std::move(images), o, reference](
                             const calibration::JobCallbacks& cb, const auto&) mutable {
    QElapsedTimer clock;
    clock.start();
    outcome->result = calibration::CalibrateIntrinsics(std::move(views), o, {}, cb, images);
    if (outcome->result->ok() && reference && reference->image_size() == outcome->result->value().camera.image_size() &&
        !cb.Cancelled())
      outcome->difference = calibration::CompareCameras(*reference, outcome->result->value().camera, 4);
    if (outcome->result->ok() && !cb.Cancelled())
      outcome->heat = UncertaintyHeat(outcome->result->value().uncertainty, outcome->result->value().camera.image_size(),
                                      &outcome->heat_scale_px);
    outcome->seconds = static_cast<double>(clock.elapsed()) / 1000.0;
  });
  emit CalibrationStarted();
  return {};
}

void IntrinsicsController::OnCalibrated() {
  const std::shared_ptr<CalibrationOutcome> o = calibration_outcome_;
  calibration_outcome_.reset();
  if (!o) return;
  if (!calibration_job_.failure().isEmpty()) {
    emit CalibrationFinished(tr("The calibration failed: %1").arg(calibration_job_.failure()));
    return;
  }
  if (!o->result) {
    emit CalibrationFinished(tr("The calibration did not run"));
    return;
  }
  if (!o->result->ok()) {
    const std::string& e = o->result->error();
    emit CalibrationFinished(e == calibration::kCancelledMessage
                                 ? tr("Calibration cancelled; the previous result is kept.")
                                 : tr("The calibration failed: %1").arg(QString::fromStdString(e)));
    return;
  }
  IntrinsicsResult r(std::move(o->result->value()));
  std::map<std::string, int> ids;
  for (size_t i = 0; i < o->input_names.size(); ++i) ids[o->input_names[i]] = o->input_ids[i];
  for (const std::string& n : r.calibration.view_names) r.view_ids.push_back(ids.count(n) ? ids[n] : -1);
  r.difference = o->difference;
  r.seconds = o->seconds;
  r.uncertainty_heat = std::move(o->heat);
  r.uncertainty_scale_px = o->heat_scale_px;
  result_.emplace(std::move(r));
  emit ResultChanged();
  emit ViewsChanged();  // their errors
  emit CalibrationFinished(QString());
}

std::optional<double> IntrinsicsController::ViewRms(int id) const {
  if (!result_) return std::nullopt;
  for (size_t i = 0; i < result_->view_ids.size(); ++i)
    if (result_->view_ids[i] == id) return result_->calibration.per_view_rms_px[i];
  return std::nullopt;
}

QStringList IntrinsicsController::Warnings() const {
  QStringList w;
  if (!result_) return w;
  const calibration::IntrinsicCalibration& c = result_->calibration;
  if (!c.undetermined.empty()) {
    w << tr("The views do not determine %1: their standard deviations are as large as they are.")
             .arg(QString::fromStdString(c.UndeterminedText()));
    if (const auto simpler = c.SimplerModel())
      w << tr("The simpler %1 model fits these views about as well (RMS %2 px): calibrate with it.")
               .arg(ModelTitle(*simpler))
               .arg(c.simpler_model_rms_px.value_or(0.0), 0, 'f', 3);
    else
      w << tr("Add views with the board tilted and near the image's edges and corners.");
  }
  for (const auto& p : c.parameters)
    if (std::isnan(p.std_dev)) {
      w << tr("The standard deviations could not be computed (a singular solve).");
      break;
    }
  for (const auto& r : c.rejected)
    w << tr("%1 was not used: %2").arg(QString::fromStdString(r.name), QString::fromStdString(r.why));
  for (const auto& n : c.notes) w << QString::fromStdString(n);
  return w;
}

QString IntrinsicsController::ModelTitle(calibration::IntrinsicModel model) {
  switch (model) {
    case calibration::IntrinsicModel::kRational: return tr("rational");
    case calibration::IntrinsicModel::kPlumbBob: return tr("plumb_bob");
    case calibration::IntrinsicModel::kFisheye: return tr("fisheye");
  }
  return {};
}

// ---- files ----

QString IntrinsicsController::SaveCamera(const fs::path& path) {
  if (!result_) return tr("Calibrate first");
  const std::string time = QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")).toStdString();
  const vision::Status s = vision::WriteCameraFile(path, result_->calibration.camera, result_->calibration.Record(time));
  if (!s) return QString::fromStdString(s.error());
  saved_path_ = path;
  if (live_) live_->SetCamera(result_->calibration.camera, /*now=*/true);
  return {};
}

QString IntrinsicsController::ExportRosCameraInfo(const fs::path& path) {
  if (!result_) return tr("Calibrate first");
  const std::string name = path.stem().string().empty() ? "camera" : path.stem().string();
  const vision::Status s = vision::WriteRosCameraInfo(path, result_->calibration.camera, name);
  if (!s) return QString::fromStdString(s.error());
  return {};
}

}  // namespace sv::widgets
