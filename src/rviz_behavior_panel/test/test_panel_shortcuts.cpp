// The panel widget's keyboard routing, offscreen and without a master: Ctrl+S inside the panel is the
// behavior's save (rviz binds it to saving its config), and a panel without an executor says so.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QMainWindow>
#include <QTest>
#include <QTreeView>

#include <ros/ros.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"

using rviz_behavior_panel::BehaviorPanelWidget;

TEST(PanelShortcuts, CtrlSInsideThePanelSavesTheBehaviorNotTheWindowsConfig) {
  QMainWindow window;
  int window_saves = 0;
  auto* window_save = new QAction("Save Config", &window);
  window.addAction(window_save);
  window_save->setShortcut(QKeySequence::Save);
  QObject::connect(window_save, &QAction::triggered, [&] { ++window_saves; });
  auto* panel = new BehaviorPanelWidget(&window);
  window.setCentralWidget(panel);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  panel->view()->setFocus();
  QApplication::setActiveWindow(&window);
  QTest::keyClick(panel->view(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_EQ(window_saves, 0);
  EXPECT_EQ(panel->message(), "not connected to an executor");
  EXPECT_TRUE(panel->lastMessageWasRefusal());
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  ros::Time::init();
  QApplication application(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
