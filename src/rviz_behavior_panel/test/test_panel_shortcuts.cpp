// The panel widget's keyboard routing, offscreen and without a master: Ctrl+S inside the panel is the
// behavior's save (rviz binds it to saving its config), Ctrl+Z / Ctrl+Shift+Z are the robot-side undo
// and redo, and a panel without an executor says so.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QMainWindow>
#include <QTest>
#include <QTreeView>

#include <ros/ros.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"

using rviz_behavior_panel::BehaviorPanelWidget;

namespace {

// A panel in a window whose own Ctrl+S action (rviz's "Save Config") counts its triggers.
class PanelShortcuts : public ::testing::Test {
 protected:
  void SetUp() override {
    auto* window_save = new QAction("Save Config", &window);
    window.addAction(window_save);
    window_save->setShortcut(QKeySequence::Save);
    QObject::connect(window_save, &QAction::triggered, [this] { ++window_saves; });
    panel = new BehaviorPanelWidget(&window);
    window.setCentralWidget(panel);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    panel->view()->setFocus();
    QApplication::setActiveWindow(&window);
  }
  QMainWindow window;
  BehaviorPanelWidget* panel = nullptr;
  int window_saves = 0;
};

}  // namespace

TEST_F(PanelShortcuts, CtrlSInsideThePanelSavesTheBehaviorNotTheWindowsConfig) {
  QTest::keyClick(panel->view(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_EQ(window_saves, 0);
  EXPECT_EQ(panel->message(), "not connected to an executor");
  EXPECT_TRUE(panel->lastMessageWasRefusal());
}

// Ctrl+Z and Ctrl+Shift+Z (or Ctrl+Y) anywhere in the panel reach its undo and redo (which, with no
// executor, say so); the buttons do the same.
TEST_F(PanelShortcuts, CtrlZAndCtrlShiftZInsideThePanelUndoAndRedo) {
  QTest::keyClick(panel->view(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(panel->message(), "undo: not connected to an executor");
  EXPECT_TRUE(panel->lastMessageWasRefusal());
  QTest::keyClick(panel->view(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(panel->message(), "redo: not connected to an executor");
  panel->findChild<QAbstractButton*>("undo")->click();
  EXPECT_EQ(panel->message(), "undo: not connected to an executor");
  QTest::keyClick(panel->view(), Qt::Key_Y, Qt::ControlModifier);
  EXPECT_EQ(panel->message(), "redo: not connected to an executor");
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  ros::Time::init();
  QApplication application(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
