#include "widgets/panels/intrinsics/coverage_grid.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace sv::widgets {

CoverageGrid::CoverageGrid(QWidget* parent) : QWidget(parent) {
  QSizePolicy p(QSizePolicy::Preferred, QSizePolicy::Preferred);
  p.setHeightForWidth(true);
  setSizePolicy(p);
  setMinimumSize(160, 120);
}

void CoverageGrid::SetCoverage(const calibration::Coverage& coverage, double aspect) {
  coverage_ = coverage;
  if (aspect > 0.1 && aspect < 10) aspect_ = aspect;
  update();
}

int CoverageGrid::heightForWidth(int w) const { return static_cast<int>(std::lround(w / aspect_)); }

void CoverageGrid::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  // The image's rectangle, centred in the widget.
  double w = width(), h = w / aspect_;
  if (h > height()) {
    h = height();
    w = h * aspect_;
  }
  const QRectF area((width() - w) / 2, (height() - h) / 2, w, h);
  p.fillRect(area, QColor(90, 90, 90));
  const auto& c = coverage_;
  if (c.grid_columns > 0 && c.grid_rows > 0 && static_cast<int>(c.corners_per_cell.size()) == c.grid_columns * c.grid_rows) {
    const int most = std::max(1, *std::max_element(c.corners_per_cell.begin(), c.corners_per_cell.end()));
    const double cw = w / c.grid_columns, ch = h / c.grid_rows;
    QFont f = font();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    p.setFont(f);
    for (int r = 0; r < c.grid_rows; ++r)
      for (int col = 0; col < c.grid_columns; ++col) {
        const int n = c.corners_in(col, r);
        const QRectF cell(area.left() + col * cw, area.top() + r * ch, cw, ch);
        QColor colour;
        if (n == 0) {
          colour = QColor(200, 60, 50);
        } else {
          const double t = std::sqrt(static_cast<double>(n) / most);  // 0..1
          colour = QColor::fromRgbF(static_cast<float>(0.85 - 0.75 * t), static_cast<float>(0.95 - 0.35 * t),
                                    static_cast<float>(0.80 - 0.65 * t));
        }
        p.fillRect(cell.adjusted(0.5, 0.5, -0.5, -0.5), colour);
        p.setPen(n == 0 ? Qt::white : Qt::black);
        p.drawText(cell, Qt::AlignCenter, QString::number(n));
      }
  }
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(area);
}

}  // namespace sv::widgets
