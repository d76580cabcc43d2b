#include "widgets/panels/colours/colours_panel.h"

#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "widgets/config/config_document.h"
#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"

namespace sv::widgets {
namespace {

int& Bound(vision::HsvRange& r, int i) {
  int* b[] = {&r.h_min, &r.h_max, &r.s_min, &r.s_max, &r.v_min, &r.v_max};
  return *b[i];
}

}  // namespace

ColoursPanel::ColoursPanel(const Workbench& bench, QWidget* parent) : Panel(parent), bench_(bench) {
  classes_ = new QTabBar(this);
  for (size_t i = 0; i < ColourClasses().size(); ++i) classes_->addTab(QString());
  hint_ = new QLabel(this);
  hint_->setWordWrap(true);
  radius_label_ = new QLabel(this);
  radius_ = new QSpinBox(this);
  radius_->setRange(0, 40);
  radius_->setValue(3);
  radius_->setSuffix(QStringLiteral(" px"));

  auto* sliders = new QGridLayout;
  for (int i = 0; i < 6; ++i) {
    slider_labels_[i] = new QLabel(this);
    sliders_[i] = new QSlider(Qt::Horizontal, this);
    spins_[i] = new QSpinBox(this);
    const int top = i < 2 ? 179 : 255;
    sliders_[i]->setRange(0, top);
    spins_[i]->setRange(0, top);
    sliders->addWidget(slider_labels_[i], i, 0);
    sliders->addWidget(sliders_[i], i, 1);
    sliders->addWidget(spins_[i], i, 2);
    auto edit = [this, i](int value) {
      if (syncing_) return;
      const std::string c = selected_class();
      vision::HsvRange r = bench_.config->Range(c);
      Bound(r, i) = value;
      // S and V: min above max is no range; push the other bound along (hue may wrap).
      if (i >= 2) {
        int& lo = Bound(r, i & ~1);
        int& hi = Bound(r, i | 1);
        if (lo > hi) (i % 2 == 0 ? hi : lo) = value;
      }
      bench_.config->SetRange(c, r, tr("slider"), QStringLiteral("slider%1").arg(i));
    };
    connect(sliders_[i], &QSlider::valueChanged, this, edit);
    connect(spins_[i], &QSpinBox::valueChanged, this, edit);
  }
  show_mask_ = new QCheckBox(this);
  show_mask_->setChecked(true);
  show_changes_ = new QCheckBox(this);
  show_changes_->setChecked(true);
  opacity_label_ = new QLabel(this);
  opacity_ = new QSlider(Qt::Horizontal, this);
  opacity_->setRange(0, 100);
  opacity_->setValue(50);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  fit_ = new QPushButton(this);
  clear_ = new QPushButton(this);
  suggest_ = new QPushButton(this);
  apply_suggestion_ = new QPushButton(this);
  apply_suggestion_->setEnabled(false);
  suggestion_text_ = new QLabel(this);
  suggestion_text_->setWordWrap(true);
  hist_h_ = new plots::HistogramPlot(QString(), QColor(200, 60, 160), this);
  hist_s_ = new plots::HistogramPlot(QString(), QColor(60, 120, 200), this);
  hist_v_ = new plots::HistogramPlot(QString(), QColor(90, 90, 90), this);
  hs_ = new plots::ScatterPlot(QString(), QString(), QRectF(0, 0, 180, 255), this);
  hs_->setMinimumHeight(160);

  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->addWidget(classes_);
  layout->addWidget(hint_);
  auto* radius_row = new QHBoxLayout;
  radius_row->addWidget(radius_label_);
  radius_row->addWidget(radius_);
  radius_row->addStretch(1);
  radius_row->addWidget(fit_);
  radius_row->addWidget(clear_);
  layout->addLayout(radius_row);
  layout->addLayout(sliders);
  auto* mask_row = new QHBoxLayout;
  mask_row->addWidget(show_mask_);
  mask_row->addWidget(show_changes_);
  mask_row->addWidget(opacity_label_);
  mask_row->addWidget(opacity_, 1);
  layout->addLayout(mask_row);
  layout->addWidget(summary_);
  auto* plots_grid = new QGridLayout;
  plots_grid->addWidget(hist_h_, 0, 0);
  plots_grid->addWidget(hist_s_, 0, 1);
  plots_grid->addWidget(hist_v_, 1, 0);
  plots_grid->addWidget(hs_, 1, 1);
  layout->addLayout(plots_grid, 1);
  auto* suggest_row = new QHBoxLayout;
  suggest_row->addWidget(suggest_);
  suggest_row->addWidget(apply_suggestion_);
  suggest_row->addStretch(1);
  layout->addLayout(suggest_row);
  layout->addWidget(suggestion_text_);
  SetScrollingContent(content, /*scroll_across=*/true);

  connect(classes_, &QTabBar::currentChanged, this, [this] {
    SyncFromConfig();
    UpdatePlots();
    UpdateOverlay();
    suggest_->setVisible(selected_class() == "green");
    apply_suggestion_->setVisible(selected_class() == "green");
    suggestion_text_->setVisible(selected_class() == "green");
  });
  // The plots cost tens of ms on a full frame: drawn only while the panel is shown, once per turn
  // of the event loop however many changes came in it.
  plots_timer_ = new QTimer(this);
  plots_timer_->setSingleShot(true);
  plots_timer_->setInterval(0);
  connect(plots_timer_, &QTimer::timeout, this, &ColoursPanel::UpdatePlots);
  connect(bench_.config, &ConfigDocument::Changed, this, [this] {
    SyncFromConfig();
    if (active_) plots_timer_->start();
  });
  connect(bench_.display, &DisplayController::Composed, this, [this] {
    if (!active_) return;
    const int a = bench_.display->changed_added(), r = bench_.display->changed_removed();
    const auto& s = tuning_.Samples(selected_class());
    summary_->setText(tr("Sample: %1 pixels of the class, %2 not of it.  Last change on this frame: %3 pixels added, %4 removed.")
                          .arg(s.positives.size())
                          .arg(s.negatives.size())
                          .arg(a)
                          .arg(r));
    // Without a sample the frame's pixels stand in for it: redrawn at most four times a second
    // while playing (the plots cost more than a frame).
    if (tuning_.Samples(selected_class()).positives.empty() && (!since_plots_.isValid() || since_plots_.elapsed() > 250)) UpdatePlots();
  });
  connect(show_mask_, &QCheckBox::toggled, this, [this] { UpdateOverlay(); });
  connect(show_changes_, &QCheckBox::toggled, this, [this] { UpdateOverlay(); });
  connect(opacity_, &QSlider::valueChanged, this, [this] { UpdateOverlay(); });
  connect(fit_, &QPushButton::clicked, this, [this] {
    const std::string c = selected_class();
    bench_.config->SetRange(c, tuning_.FitToSamples(c, bench_.config->Range(c)), tr("fitted to the samples"));
  });
  connect(clear_, &QPushButton::clicked, this, [this] {
    const std::string c = selected_class();
    const ColourSamples saved = tuning_.Samples(c);
    // Clearing keeps the range; it is one undo step like the rest.
    bench_.config->SetRange(c, bench_.config->Range(c), tr("samples cleared"), {}, [this, c, saved](bool redo) {
      tuning_.Clear(c);
      if (!redo) {
        tuning_.Add(c, saved.positives, false);
        tuning_.Add(c, saved.negatives, true);
      }
    });
  });
  connect(suggest_, &QPushButton::clicked, this, &ColoursPanel::Suggest);
  connect(apply_suggestion_, &QPushButton::clicked, this, &ColoursPanel::ApplySuggestion);
  Retranslate();
  SyncFromConfig();
  UpdatePlots();
}

void ColoursPanel::Retranslate() {
  const QString names[] = {tr("Field green"), tr("White"), tr("Black"), tr("Ball")};
  for (int i = 0; i < classes_->count() && i < 4; ++i) classes_->setTabText(i, names[i]);
  classes_->setTabToolTip(3, tr("The ball's main colour, whose outlines give the ball candidates (white; a venue with coloured balls sets its colour)"));
  hint_->setText(tr("Click the image to add the pixels around the click to this colour, drag a rectangle to add a region; "
                    "hold Shift to mark pixels as not of this colour. Ctrl+Z takes a step back."));
  radius_label_->setText(tr("Click radius:"));
  const QString bounds[] = {tr("H min"), tr("H max"), tr("S min"), tr("S max"), tr("V min"), tr("V max")};
  for (int i = 0; i < 6; ++i) slider_labels_[i]->setText(bounds[i]);
  sliders_[0]->setToolTip(tr("Lowest hue (0..179; a minimum above the maximum wraps around red)"));
  show_mask_->setText(tr("Mask over the image"));
  show_changes_->setText(tr("Highlight changes"));
  show_changes_->setToolTip(tr("Pixels the last change added are drawn green, those it removed red"));
  opacity_label_->setText(tr("Opacity:"));
  fit_->setText(tr("Fit to samples"));
  fit_->setToolTip(tr("Set the range from the collected samples alone"));
  clear_->setText(tr("Clear samples"));
  suggest_->setText(tr("Suggest field green"));
  suggest_->setToolTip(tr("Find the dominant green below the horizon in this frame"));
  apply_suggestion_->setText(tr("Apply suggestion"));
  hist_h_->SetTitle(tr("Hue"));
  hist_s_->SetTitle(tr("Saturation"));
  hist_v_->SetTitle(tr("Value"));
  hs_->SetAxisTitles(tr("H"), tr("S"));
  if (suggestion_)
    suggestion_text_->setText(tr("Suggested: H %1..%2, S %3..%4, V %5..%6 (dominant hue %7; holds %8 % of the pixels below the horizon)")
                                  .arg(suggestion_->range.h_min)
                                  .arg(suggestion_->range.h_max)
                                  .arg(suggestion_->range.s_min)
                                  .arg(suggestion_->range.s_max)
                                  .arg(suggestion_->range.v_min)
                                  .arg(suggestion_->range.v_max)
                                  .arg(suggestion_->mode_hue)
                                  .arg(100 * suggestion_->share, 0, 'f', 0));
}

std::string ColoursPanel::selected_class() const {
  const int i = std::max(0, classes_->currentIndex());
  return ColourClasses()[static_cast<size_t>(i)].key;
}

void ColoursPanel::SelectClass(const std::string& colour_class) {
  for (size_t i = 0; i < ColourClasses().size(); ++i)
    if (colour_class == ColourClasses()[i].key) classes_->setCurrentIndex(static_cast<int>(i));
}

void ColoursPanel::SetActive(bool active) {
  active_ = active;
  UpdateOverlay();
  if (active_) plots_timer_->start();
}

void ColoursPanel::UpdateOverlay() {
  if (!active_ || !show_mask_->isChecked()) {
    bench_.display->SetMaskOverlay(std::nullopt);
    return;
  }
  MaskOverlay o;
  o.colour_class = selected_class();
  o.opacity = opacity_->value() / 100.0;
  o.show_changes = show_changes_->isChecked();
  bench_.display->SetMaskOverlay(o);
}

const cv::Mat& ColoursPanel::FrameHsv() {
  const auto f = bench_.live->current();
  if (!f) {
    hsv_.release();
    return hsv_;
  }
  if (f->sequence != hsv_sequence_ || hsv_.empty()) {
    cv::cvtColor(f->frame.bgr, hsv_, cv::COLOR_BGR2HSV);
    hsv_sequence_ = f->sequence;
  }
  return hsv_;
}

void ColoursPanel::AddSample(const std::vector<cv::Vec3b>& pixels, bool negative, const QString& what) {
  if (pixels.empty()) return;
  const std::string c = selected_class();
  const vision::HsvRange next = tuning_.RangeAfter(c, bench_.config->Range(c), pixels, negative);
  bench_.config->SetRange(c, next, what, {}, [this, c, pixels, negative](bool redo) {
    if (redo) tuning_.Add(c, pixels, negative);
    else tuning_.RemoveLast(c, pixels.size(), negative);
  });
}

void ColoursPanel::ImageClicked(QPointF view_px, Qt::KeyboardModifiers modifiers) {
  const auto p = bench_.display->ToFramePixel(view_px);
  const cv::Mat& hsv = FrameHsv();
  if (!p || hsv.empty()) return;
  const bool negative = modifiers & Qt::ShiftModifier;
  const cv::Point at(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())));
  AddSample(calibration::PixelsInDisc(hsv, at, radius_->value()), negative,
            negative ? tr("marked not of the class at %1, %2").arg(at.x).arg(at.y) : tr("sample added at %1, %2").arg(at.x).arg(at.y));
}

void ColoursPanel::ImageRectangle(QRectF view_px, Qt::KeyboardModifiers modifiers) {
  const cv::Mat& hsv = FrameHsv();
  if (hsv.empty()) return;
  // The rectangle's corners in the frame (the same in every mode but the undistorted one, where
  // this is the frame rectangle around the mapped corners).
  std::vector<cv::Point2d> corners;
  for (const QPointF& q : {view_px.topLeft(), view_px.topRight(), view_px.bottomLeft(), view_px.bottomRight()})
    if (const auto p = bench_.display->ToFramePixel(q)) corners.emplace_back(p->x(), p->y());
  if (corners.empty()) return;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const auto& c : corners) {
    x0 = std::min(x0, c.x);
    y0 = std::min(y0, c.y);
    x1 = std::max(x1, c.x);
    y1 = std::max(y1, c.y);
  }
  const cv::Rect r(static_cast<int>(std::ceil(x0)), static_cast<int>(std::ceil(y0)), static_cast<int>(std::floor(x1) - std::ceil(x0)) + 1,
                   static_cast<int>(std::floor(y1) - std::ceil(y0)) + 1);
  const bool negative = modifiers & Qt::ShiftModifier;
  AddSample(calibration::PixelsInRect(hsv, r), negative,
            negative ? tr("region marked not of the class (%1 x %2 px)").arg(r.width).arg(r.height)
                     : tr("region added (%1 x %2 px)").arg(r.width).arg(r.height));
}

void ColoursPanel::SyncFromConfig() {
  const vision::HsvRange r = bench_.config->Range(selected_class());
  syncing_ = true;
  for (int i = 0; i < 6; ++i) {
    vision::HsvRange copy = r;
    const int v = Bound(copy, i);
    sliders_[i]->setValue(v);
    spins_[i]->setValue(v);
  }
  syncing_ = false;
}

void ColoursPanel::UpdatePlots() {
  since_plots_.restart();
  const std::string c = selected_class();
  std::vector<cv::Vec3b> px = tuning_.Samples(c).positives;
  if (px.empty()) {
    // No sample yet: the frame's pixels in the range stand in (every 4th, to keep it quick).
    const auto f = bench_.live->current();
    const cv::Mat& hsv = FrameHsv();
    cv::Mat mask;
    if (f) mask = bench_.display->ClassMask(*f, c);
    if (!hsv.empty() && !mask.empty() && mask.size() == hsv.size())
      for (int y = 0; y < hsv.rows; y += 2)
        for (int x = 0; x < hsv.cols; x += 2)
          if (mask.at<uchar>(y, x)) px.push_back(hsv.at<cv::Vec3b>(y, x));
  }
  const ColourTuning::Histograms h = ColourTuning::Histogram(px);
  const vision::HsvRange r = bench_.config->Range(c);
  hist_h_->SetCounts(h.h, 0, 1);
  hist_s_->SetCounts(h.s, 0, 4);
  hist_v_->SetCounts(h.v, 0, 4);
  hist_h_->SetMarkers({static_cast<double>(r.h_min), r.h_max + 1.0});
  hist_s_->SetMarkers({static_cast<double>(r.s_min), r.s_max + 1.0});
  hist_v_->SetMarkers({static_cast<double>(r.v_min), r.v_max + 1.0});
  std::vector<QPointF> pts;
  const size_t step = std::max<size_t>(1, px.size() / 3000);
  for (size_t i = 0; i < px.size(); i += step) pts.emplace_back(px[i][0], px[i][1]);
  hs_->Replace(pts);
  if (r.h_min <= r.h_max) hs_->SetBoxes({QRectF(QPointF(r.h_min, r.s_min), QPointF(r.h_max + 1, r.s_max + 1))});
  else hs_->SetBoxes({QRectF(QPointF(r.h_min, r.s_min), QPointF(180, r.s_max + 1)), QRectF(QPointF(0, r.s_min), QPointF(r.h_max + 1, r.s_max + 1))});
}

void ColoursPanel::Suggest() {
  const auto f = bench_.live->current();
  const cv::Mat& hsv = FrameHsv();
  if (!f || hsv.empty()) return;
  cv::Mat below;
  if (f->frame.has_pose && f->camera) below = vision::Projection(*f->camera, f->frame.ego_from_camera).BelowHorizonMask();
  suggestion_ = calibration::SuggestFieldGreen(hsv, below);
  apply_suggestion_->setEnabled(suggestion_.has_value());
  if (!suggestion_) suggestion_text_->setText(tr("No green found in this frame to suggest."));
  else Retranslate();
}

void ColoursPanel::ApplySuggestion() {
  if (!suggestion_) return;
  SelectClass("green");
  bench_.config->SetRange("green", suggestion_->range, tr("suggestion applied"));
}

}  // namespace sv::widgets
