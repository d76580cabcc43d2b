#pragma once
// Keys that an input widget with the focus uses itself (arrows, Space, Home/End, Page Up/Down)
// reach that widget, not the window's shortcuts: the arrow keys step the transport everywhere
// except in a slider, spin box, text field, list or table being edited with them. Install once on
// the application (qApp->installEventFilter).
#include <QObject>

namespace sv::widgets {

class InputKeysFirst : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace sv::widgets
