#pragma once
// The Colours panel (HSV tuning): one tab per colour class the pipeline uses (field green, white,
// black), green first. While it is active a click on the image adds the pixels around the click
// (radius adjustable) to the selected class, a dragged rectangle adds a region, and Shift marks
// pixels as not of the class; the range follows robustly (ColourTuning) and can be set with the
// H / S / V sliders too. Every change is one undo step and reaches the running pipeline at once.
// The class's mask is laid over the image (opacity adjustable) with the pixels the last change
// added and removed highlighted; histograms of the sample per channel with the range's bounds, an
// H-S plot, and a suggestion for field green from the frame itself (applied only on request).
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QSpinBox>
#include <QTabBar>
#include <array>
#include <optional>

#include "calibration/colour_range_fit.h"
#include "widgets/panels/colours/colour_tuning.h"
#include "widgets/panels/panel.h"
#include "widgets/plots/plots.h"

namespace sv::widgets {

class ColoursPanel : public Panel {
  Q_OBJECT

 public:
  explicit ColoursPanel(const Workbench& bench, QWidget* parent = nullptr);
  QString id() const override { return QStringLiteral("colours"); }
  QString title() const override { return tr("Colours"); }
  void Retranslate() override;
  bool picks_pixels() const override { return true; }
  void SetActive(bool active) override;
  void ImageClicked(QPointF view_px, Qt::KeyboardModifiers modifiers) override;
  void ImageRectangle(QRectF view_px, Qt::KeyboardModifiers modifiers) override;

  // For tests and the window: the selected class and its controls.
  std::string selected_class() const;
  void SelectClass(const std::string& colour_class);
  QSlider* slider(int bound) const { return sliders_[static_cast<size_t>(bound)]; }  // 0..5: h_min h_max s_min s_max v_min v_max
  QSpinBox* radius() const { return radius_; }
  const ColourTuning& tuning() const { return tuning_; }
  const std::optional<calibration::GreenSuggestion>& suggestion() const { return suggestion_; }
  void Suggest();          // computes the field green suggestion from the current frame
  void ApplySuggestion();  // sets green to it (one undo step)

 private:
  void AddSample(const std::vector<cv::Vec3b>& pixels, bool negative, const QString& what);
  void SyncFromConfig();
  void UpdatePlots();
  void UpdateOverlay();
  const cv::Mat& FrameHsv();

  Workbench bench_;
  ColourTuning tuning_;
  bool active_ = false;
  QTabBar* classes_ = nullptr;
  QLabel* hint_ = nullptr;
  QLabel* radius_label_ = nullptr;
  QSpinBox* radius_ = nullptr;
  std::array<QLabel*, 6> slider_labels_{};
  std::array<QSlider*, 6> sliders_{};
  std::array<QSpinBox*, 6> spins_{};
  QCheckBox* show_mask_ = nullptr;
  QCheckBox* show_changes_ = nullptr;
  QLabel* opacity_label_ = nullptr;
  QSlider* opacity_ = nullptr;
  QTimer* plots_timer_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* fit_ = nullptr;
  QPushButton* clear_ = nullptr;
  QPushButton* suggest_ = nullptr;
  QPushButton* apply_suggestion_ = nullptr;
  QLabel* suggestion_text_ = nullptr;
  plots::HistogramPlot* hist_h_ = nullptr;
  plots::HistogramPlot* hist_s_ = nullptr;
  plots::HistogramPlot* hist_v_ = nullptr;
  plots::ScatterPlot* hs_ = nullptr;
  bool syncing_ = false;
  std::optional<calibration::GreenSuggestion> suggestion_;
  cv::Mat hsv_;
  uint64_t hsv_sequence_ = 0;
  QElapsedTimer since_plots_;
};

}  // namespace sv::widgets
