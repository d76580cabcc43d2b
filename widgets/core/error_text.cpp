#include "widgets/core/error_text.h"

#include <QCoreApplication>

namespace sv::widgets {
namespace {

// One template per code, in ErrorCode's order (the first, kUnspecified, has none).
const char* const kTemplates[] = {
    nullptr,
    QT_TRANSLATE_NOOP("ErrorText", "%1: no such file or folder"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: no such folder"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: not a folder"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: is a folder, not a file"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: cannot read (%2)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: cannot write (%2)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: the file is empty"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: cannot be read as YAML (%2)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: bad value (%2)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: unknown key"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: no images (png, jpg, bmp, ppm, tif) in this folder"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: cannot decode the image"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: cannot open as a video (unknown format or codec)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: no frame of this video decodes (truncated, or not a video)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: no such camera device (is it plugged in?)"),
    QT_TRANSLATE_NOOP("ErrorText", "%1: cannot open the camera (%2)"),
    QT_TRANSLATE_NOOP("ErrorText", "no input given"),
};
static_assert(std::size(kTemplates) == static_cast<size_t>(vision::ErrorCode::kUnknownInput) + 1,
              "one template per ErrorCode");

}  // namespace

QString ErrorText(const vision::Error& e) {
  const size_t code = static_cast<size_t>(e.code);
  if (code == 0 || code >= std::size(kTemplates)) return QString::fromStdString(e.message);
  QString t = QCoreApplication::translate("ErrorText", kTemplates[code]);
  const int placeholders = t.count(QLatin1Char('%'));
  for (size_t i = 0; i < e.args.size() && static_cast<int>(i) < placeholders; ++i) t = t.arg(QString::fromStdString(e.args[i]));
  return t;
}

}  // namespace sv::widgets
