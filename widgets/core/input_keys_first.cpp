#include "widgets/core/input_keys_first.h"

#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace sv::widgets {

bool InputKeysFirst::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride) return QObject::eventFilter(watched, event);
  const auto* key = static_cast<QKeyEvent*>(event);
  if (key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return false;
  switch (key->key()) {
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_Space:
    case Qt::Key_Home:
    case Qt::Key_End:
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
      break;
    default:
      return false;
  }
  const bool text = qobject_cast<QLineEdit*>(watched) || qobject_cast<QTextEdit*>(watched) ||
                    qobject_cast<QPlainTextEdit*>(watched) || qobject_cast<QAbstractSpinBox*>(watched);
  const bool uses_arrows = text || qobject_cast<QAbstractSlider*>(watched) || qobject_cast<QComboBox*>(watched) ||
                           qobject_cast<QAbstractItemView*>(watched);
  // Space is the play key except where it types or toggles an edited item.
  if (key->key() == Qt::Key_Space ? text : uses_arrows) event->accept();
  return false;
}

}  // namespace sv::widgets
