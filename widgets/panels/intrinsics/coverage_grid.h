#pragma once
// The coverage of the image by the captured views' corners as a heat grid in the image's aspect:
// cells no corner reached red, the others from pale to deep green by their count (the count
// written in each).
#include <QWidget>

#include "calibration/coverage.h"

namespace sv::widgets {

class CoverageGrid : public QWidget {
  Q_OBJECT

 public:
  explicit CoverageGrid(QWidget* parent = nullptr);
  void SetCoverage(const calibration::Coverage& coverage, double aspect);
  const calibration::Coverage& coverage() const { return coverage_; }
  QSize sizeHint() const override { return {240, 180}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  calibration::Coverage coverage_;
  double aspect_ = 4.0 / 3.0;  // width / height
};

}  // namespace sv::widgets
