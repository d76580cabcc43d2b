#pragma once
// The panel pattern: one workflow = one Panel (a widget in widgets/panels/<workflow>/) over a
// controller that holds its logic and is testable without a window. The main window only puts
// each panel into a QDockWidget, and routes the image view's clicks to the panel whose dock was
// raised last if that panel picks pixels. Every visible string is set in Retranslate(), which runs
// again when the language changes.
#include <QEvent>
#include <QPointF>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QRectF>
#include <QScrollArea>
#include <QString>
#include <QWidget>

namespace sv::widgets {

class LiveController;
class ConfigDocument;
class DisplayController;
class ImageView;

// What every panel may use: the live view, the config being edited, the display and the view.
struct Workbench {
  LiveController* live = nullptr;
  ConfigDocument* config = nullptr;
  DisplayController* display = nullptr;
  ImageView* view = nullptr;
};

class Panel : public QWidget {
  Q_OBJECT

 public:
  explicit Panel(QWidget* parent = nullptr) : QWidget(parent) {}
  // Its name on the command line (--panel) and in the settings: "pipeline", "colours", ...
  virtual QString id() const = 0;
  // Its dock's title, translated.
  virtual QString title() const = 0;
  virtual void Retranslate() = 0;

  // Whether left clicks on the image are this panel's (picking pixels) while it is active.
  virtual bool picks_pixels() const { return false; }
  // The panel's dock was raised (true) or hidden behind another (false).
  virtual void SetActive(bool /*active*/) {}
  // Clicks and dragged rectangles on the image, in view pixels, while this panel picks pixels.
  virtual void ImageClicked(QPointF /*view_px*/, Qt::KeyboardModifiers /*modifiers*/) {}
  virtual void ImageRectangle(QRectF /*view_px*/, Qt::KeyboardModifiers /*modifiers*/) {}
  // The panel's own undo history (its edits that are not config edits: correspondences, captured
  // views, samples); Edit → Undo follows the active panel's stack, else the config's.
  virtual QUndoStack* undo_stack() { return nullptr; }
  // The window is closing: a panel with unsaved work (correspondences, offsets) asks whether to
  // save it; false when the user cancels, and the window stays open.
  virtual bool ConfirmClose() { return true; }

 signals:
  void TitleChanged();

 protected:
  // Puts `content` (the panel's controls) into the panel, scrolling vertically when the dock is
  // shorter. Labels wrap to the dock's width unless `scroll_across` (content that needs its width,
  // like the Kinematics panel's field diagram beside the magnifier).
  void SetScrollingContent(QWidget* content, bool scroll_across = false) {
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    if (!scroll_across) scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
  }

  void changeEvent(QEvent* event) override {
    if (event->type() == QEvent::LanguageChange) {
      Retranslate();
      emit TitleChanged();
    }
    QWidget::changeEvent(event);
  }
};

}  // namespace sv::widgets
