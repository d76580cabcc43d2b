#pragma once
// ConfigDocument: the pipeline config being edited, shared by the Parameters and Colours panels:
// the value, the file it came from, an undo stack (QUndoStack) over every change, and whether it
// differs from the file (the stack's clean state). Saving is atomic (QSaveFile). Each change
// emits Changed with the new config, which the live view runs from the next frame on.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>

#include "vision/pipeline/hsv_range.h"
#include "vision/pipeline/pipeline_config.h"
#include "vision/pipeline/pipeline_parameters.h"

namespace sv::widgets {

// The colour classes a user tunes, by their config key ("green", "white", "black", "ball_colour").
struct ColourClass {
  const char* key;
  vision::HsvRange vision::PipelineConfig::*range;
};
const std::vector<ColourClass>& ColourClasses();

class ConfigDocument : public QObject {
  Q_OBJECT

 public:
  explicit ConfigDocument(vision::PipelineConfig config = {}, QString path = {}, QObject* parent = nullptr);

  const vision::PipelineConfig& config() const { return config_; }
  QString path() const { return path_; }  // empty: never saved, no file
  bool modified() const { return !undo_.isClean(); }
  QUndoStack* undo_stack() { return &undo_; }

  // One parameter (pipeline_parameters.h keys). A bad value changes nothing and returns the reason
  // (translated); consecutive edits of the same key merge into one undo step.
  QString SetParameter(const std::string& key, const vision::ParameterValue& value);
  QString ResetParameter(const std::string& key);  // to its default
  void ResetAll();
  // A colour class's range (ColourClasses()); `what` names the change in the undo history
  // ("sample added"). Consecutive changes with the same non-empty `merge_key` are one undo step
  // (one slider's drag). `side`, when given, is part of the same undo step: called with true when
  // the change is done or redone, false when undone (the Colours panel adds and takes back the
  // clicked samples with it).
  void SetRange(const std::string& colour_class, const vision::HsvRange& range, const QString& what, const QString& merge_key = {},
                std::function<void(bool redo)> side = {});
  vision::HsvRange Range(const std::string& colour_class) const;
  // Replaces the whole config as one undo step.
  void Replace(const vision::PipelineConfig& config, const QString& what);

  // Opens a config file: on success the undo history starts again; on failure nothing changes
  // and the reason is returned (translated).
  QString Open(const QString& path);
  // Saves atomically to `path` (and from then on that is the document's file); the reason on
  // failure, nothing written.
  QString SaveAs(const QString& path);
  QString Save() { return SaveAs(path_); }

 signals:
  void Changed(const vision::PipelineConfig& config);
  void PathChanged(const QString& path);
  void ModifiedChanged(bool modified);

 private:
  friend class ConfigChange;
  void Apply(const vision::PipelineConfig& config);  // by the undo commands

  vision::PipelineConfig config_;
  QString path_;
  QUndoStack undo_;
};

}  // namespace sv::widgets
