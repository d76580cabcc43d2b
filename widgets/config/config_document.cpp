#include "widgets/config/config_document.h"

#include <QCoreApplication>
#include <QSaveFile>
#include <QUndoCommand>

#include "widgets/core/error_text.h"

namespace sv::widgets {

const std::vector<ColourClass>& ColourClasses() {
  static const std::vector<ColourClass> classes = {
      {"green", &vision::PipelineConfig::green},
      {"white", &vision::PipelineConfig::white},
      {"black", &vision::PipelineConfig::black},
      {"ball_colour", &vision::PipelineConfig::ball_colour},
  };
  return classes;
}

// One change: the config before and after. Consecutive changes with the same merge key (one
// parameter, one colour class's sliders) become one step.
class ConfigChange : public QUndoCommand {
 public:
  ConfigChange(ConfigDocument* doc, vision::PipelineConfig before, vision::PipelineConfig after, const QString& text, QString merge_key,
               std::function<void(bool)> side = {})
      : QUndoCommand(text),
        doc_(doc),
        before_(std::move(before)),
        after_(std::move(after)),
        merge_key_(std::move(merge_key)),
        side_(std::move(side)) {}
  void undo() override {
    if (side_) side_(false);
    doc_->Apply(before_);
  }
  void redo() override {
    if (side_) side_(true);
    doc_->Apply(after_);
  }
  int id() const override { return merge_key_.isEmpty() || side_ ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const ConfigChange*>(other);
    if (o->merge_key_ != merge_key_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  ConfigDocument* doc_;
  vision::PipelineConfig before_, after_;
  QString merge_key_;
  std::function<void(bool)> side_;
};

ConfigDocument::ConfigDocument(vision::PipelineConfig config, QString path, QObject* parent)
    : QObject(parent), config_(std::move(config)), path_(std::move(path)) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit ModifiedChanged(!clean); });
}

void ConfigDocument::Apply(const vision::PipelineConfig& config) {
  config_ = config;
  emit Changed(config_);
}

QString ConfigDocument::SetParameter(const std::string& key, const vision::ParameterValue& value) {
  vision::PipelineConfig after = config_;
  if (vision::Status s = vision::SetParameter(after, key, value); !s) return ErrorText(s);
  const QString k = QString::fromStdString(key);
  undo_.push(new ConfigChange(this, config_, std::move(after), tr("Set %1").arg(k), "parameter:" + k));
  return {};
}

QString ConfigDocument::ResetParameter(const std::string& key) {
  auto def = vision::GetParameter(vision::PipelineConfig{}, key);
  if (!def) return ErrorText(def);
  vision::PipelineConfig after = config_;
  if (vision::Status s = vision::SetParameter(after, key, def.value()); !s) return ErrorText(s);
  undo_.push(new ConfigChange(this, config_, std::move(after), tr("Reset %1").arg(QString::fromStdString(key)), {}));
  return {};
}

void ConfigDocument::ResetAll() { Replace(vision::PipelineConfig{}, tr("Reset every parameter")); }

void ConfigDocument::Replace(const vision::PipelineConfig& config, const QString& what) {
  undo_.push(new ConfigChange(this, config_, config, what, {}));
}

vision::HsvRange ConfigDocument::Range(const std::string& colour_class) const {
  for (const ColourClass& c : ColourClasses())
    if (colour_class == c.key) return config_.*c.range;
  return {};
}

void ConfigDocument::SetRange(const std::string& colour_class, const vision::HsvRange& range, const QString& what, const QString& merge_key,
                              std::function<void(bool)> side) {
  for (const ColourClass& c : ColourClasses()) {
    if (colour_class != c.key) continue;
    std::string why;
    if (!range.Check(&why)) return;
    vision::PipelineConfig after = config_;
    after.*c.range = range;
    const QString k = QString::fromLatin1(c.key);
    undo_.push(new ConfigChange(this, config_, std::move(after), QStringLiteral("%1: %2").arg(k, what),
                                merge_key.isEmpty() ? QString() : "range:" + k + ":" + merge_key, std::move(side)));
    return;
  }
}

QString ConfigDocument::Open(const QString& path) {
  auto c = vision::ReadPipelineConfig(path.toStdString());
  if (!c) return ErrorText(c);
  config_ = c.value();
  path_ = path;
  undo_.clear();
  undo_.setClean();
  emit Changed(config_);
  emit PathChanged(path_);
  emit ModifiedChanged(false);
  return {};
}

QString ConfigDocument::SaveAs(const QString& path) {
  if (path.isEmpty()) return tr("no file name given");
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return tr("%1: cannot write (%2)").arg(path, file.errorString());
  const std::string text = vision::FormatPipelineConfig(config_);
  if (file.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) || !file.commit())
    return tr("%1: cannot write (%2)").arg(path, file.errorString());
  if (path != path_) {
    path_ = path;
    emit PathChanged(path_);
  }
  undo_.setClean();
  return {};
}

}  // namespace sv::widgets
