// The config being edited: changes are undoable (slider drags merge into one step), saving is
// atomic and reads back equal, and bad files or values change nothing and say why.
#include "widgets/config/config_document.h"

#include <QSignalSpy>
#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace sv::widgets {
namespace {

TEST(ConfigDocumentTest, ParameterEditsAreUndoableAndMergePerKey) {
  ConfigDocument doc;
  QSignalSpy changed(&doc, &ConfigDocument::Changed);
  EXPECT_FALSE(doc.modified());
  ASSERT_TRUE(doc.SetParameter("field_lines.canny_low", 30.0).isEmpty());
  ASSERT_TRUE(doc.SetParameter("field_lines.canny_low", 31.0).isEmpty());  // merges
  ASSERT_TRUE(doc.SetParameter("field_lines.hough_threshold", 20).isEmpty());
  EXPECT_EQ(doc.undo_stack()->count(), 2);
  EXPECT_TRUE(doc.modified());
  EXPECT_EQ(changed.count(), 3);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.config().field_lines.hough_threshold, vision::PipelineConfig{}.field_lines.hough_threshold);
  EXPECT_EQ(doc.config().field_lines.canny_low, 31.0);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.config().field_lines.canny_low, vision::PipelineConfig{}.field_lines.canny_low);
  EXPECT_FALSE(doc.modified());
  doc.undo_stack()->redo();
  EXPECT_EQ(doc.config().field_lines.canny_low, 31.0);
  // Refused: nothing changes, the reason names the key.
  const QString why = doc.SetParameter("field_lines.canny_low", 99999.0);
  EXPECT_TRUE(why.contains("field_lines.canny_low")) << why.toStdString();
  EXPECT_EQ(doc.config().field_lines.canny_low, 31.0);
  EXPECT_EQ(doc.undo_stack()->index(), 1);
}

TEST(ConfigDocumentTest, RangeSlidersMergeAndSamplesTravelWithTheirStep) {
  ConfigDocument doc;
  vision::HsvRange r = doc.Range("green");
  r.h_min = 31;
  doc.SetRange("green", r, "slider", "h_min");
  r.h_min = 33;
  doc.SetRange("green", r, "slider", "h_min");
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  r.s_min = 70;
  doc.SetRange("green", r, "slider", "s_min");  // another slider: another step
  EXPECT_EQ(doc.undo_stack()->count(), 2);
  doc.undo_stack()->undo();
  int side = 0;
  r.v_min = 10;
  r.s_min = vision::PipelineConfig{}.green.s_min;
  doc.SetRange("green", r, "sample", {}, [&](bool redo) { side += redo ? 1 : -1; });
  EXPECT_EQ(side, 1);
  EXPECT_EQ(doc.Range("green").v_min, 10);
  doc.undo_stack()->undo();
  EXPECT_EQ(side, 0);
  EXPECT_EQ(doc.Range("green").v_min, vision::PipelineConfig{}.green.v_min);
  EXPECT_EQ(doc.Range("green").h_min, 33);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.Range("green").h_min, vision::PipelineConfig{}.green.h_min);
}

TEST(ConfigDocumentTest, SaveIsAtomicReadsBackEqualAndOpenRefusesBadFiles) {
  test::ScratchDir dir;
  ConfigDocument doc;
  ASSERT_TRUE(doc.SetParameter("goal_posts.goal_width_m", 2.25).isEmpty());
  vision::HsvRange r = doc.Range("white");
  r.v_min = 171;
  doc.SetRange("white", r, "slider", "v_min");
  const QString path = QString::fromStdString((dir / "tuned.yaml").string());
  QSignalSpy path_changed(&doc, &ConfigDocument::PathChanged);
  ASSERT_TRUE(doc.SaveAs(path).isEmpty());
  EXPECT_EQ(path_changed.count(), 1);
  EXPECT_FALSE(doc.modified());
  auto back = vision::ReadPipelineConfig(path.toStdString());
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(vision::FormatPipelineConfig(back.value()), vision::FormatPipelineConfig(doc.config()));
  // No temporary file left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  // An unwritable place: an error, the document still modified-free and on its old path.
  EXPECT_FALSE(doc.SaveAs(QString::fromStdString((dir / "no/such/folder/x.yaml").string())).isEmpty());
  EXPECT_EQ(doc.path(), path);

  test::WriteText(dir / "bad.yaml", "%YAML:1.0\n---\nfield_lines:\n   canny_low: banana\n");
  ConfigDocument other;
  ASSERT_TRUE(other.SetParameter("field_lines.canny_low", 40.0).isEmpty());
  const QString why = other.Open(QString::fromStdString((dir / "bad.yaml").string()));
  EXPECT_TRUE(why.contains("bad.yaml")) << why.toStdString();
  EXPECT_EQ(other.config().field_lines.canny_low, 40.0);  // unchanged
  EXPECT_TRUE(other.modified());
  ASSERT_TRUE(other.Open(path).isEmpty());
  EXPECT_EQ(other.config().goal_posts.goal_width_m, 2.25);
  EXPECT_FALSE(other.modified());
  EXPECT_EQ(other.undo_stack()->count(), 0);
}

}  // namespace
}  // namespace sv::widgets
