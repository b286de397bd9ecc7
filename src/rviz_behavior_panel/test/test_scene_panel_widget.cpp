// The scene panel's widget offscreen, no master: the robot's SceneState in its two tables (a stale
// object's reason in red, the selection kept across updates), each button's EditScene request, and
// the robot's answer shown; an edit with nothing selected or no robot is refused in the panel.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include "rviz_behavior_panel/scene_panel_widget.h"

using rviz_behavior_panel::ScenePanelWidget;

namespace {
behavior_msgs::SceneState twoObjects() {
  behavior_msgs::SceneState state;
  behavior_msgs::SceneObjectStatus door;
  door.name = "door";
  door.type = "Door";
  door.frame_id = "scene/door";
  door.frozen = true;
  door.ready = true;
  door.summary = "hinge on the right";
  door.age = 4.3;
  behavior_msgs::SceneObjectStatus ball;
  ball.name = "ball";
  ball.type = "DetectedObject";
  ball.frame_id = "scene/ball";
  ball.ready = false;
  ball.reason = "scene object 'ball' is stale for 2.3 s (timeout 1.0 s)";
  ball.age = 2.3;
  state.objects = {door, ball};
  behavior_msgs::SceneDetection lever;
  lever.id = 7;
  lever.class_name = "door_lever";
  lever.stable = true;
  lever.confidence = 0.9f;
  lever.age = 12.0;
  lever.last_seen_age = 0.1;
  state.detections = {lever};
  return state;
}

struct Sent {
  std::vector<behavior_msgs::EditScene::Request> requests;
};
}  // namespace

TEST(ScenePanelWidget, ShowsObjectsAndDetections) {
  ScenePanelWidget widget;
  widget.showState(twoObjects());
  ASSERT_EQ(widget.objects()->rowCount(), 2);
  EXPECT_EQ(widget.objects()->item(0, 0)->text(), "door");
  EXPECT_EQ(widget.objects()->item(0, 2)->text(), "frozen, ready: hinge on the right");
  EXPECT_EQ(widget.objects()->item(0, 3)->text(), "4.3");
  EXPECT_EQ(widget.objects()->item(1, 2)->text(), "scene object 'ball' is stale for 2.3 s (timeout 1.0 s)");
  EXPECT_EQ(widget.objects()->item(1, 2)->foreground().color(), QColor(Qt::red));
  ASSERT_EQ(widget.detections()->rowCount(), 1);
  EXPECT_EQ(widget.detections()->item(0, 0)->text(), "7");
  EXPECT_EQ(widget.detections()->item(0, 2)->text(), "stable");
  EXPECT_EQ(widget.detections()->item(0, 3)->text(), "0.90");
  behavior_msgs::SceneState empty;
  widget.showState(empty);  // the robot cleared its scene
  EXPECT_EQ(widget.objects()->rowCount(), 0);
  EXPECT_EQ(widget.detections()->rowCount(), 0);
}

TEST(ScenePanelWidget, ButtonsSendTheSelectedObjectsEdits) {
  ScenePanelWidget widget;
  Sent sent;
  widget.setEditSender([&](const behavior_msgs::EditScene::Request& r) { sent.requests.push_back(r); });
  widget.showState(twoObjects());
  QTest::mouseClick(widget.button("freeze"), Qt::LeftButton);
  EXPECT_TRUE(sent.requests.empty());  // nothing selected: refused here
  EXPECT_EQ(widget.status()->text(), "refused: select an object first");
  widget.objects()->selectRow(1);
  widget.showState(twoObjects());  // an update keeps the selection
  QTest::mouseClick(widget.button("freeze"), Qt::LeftButton);
  QTest::mouseClick(widget.button("delete"), Qt::LeftButton);
  QTest::mouseClick(widget.button("clear"), Qt::LeftButton);
  widget.setupName()->setText("yellow");
  widget.setupType()->setCurrentText("DetectedObject");
  widget.setupFields()->setText(R"({"detectionClass": "sports_ball/yellow"})");
  QTest::mouseClick(widget.button("setup"), Qt::LeftButton);
  ASSERT_EQ(sent.requests.size(), 4u);
  EXPECT_EQ(sent.requests[0].operation, "freeze");
  EXPECT_EQ(sent.requests[0].object_name, "ball");
  EXPECT_EQ(sent.requests[1].operation, "delete");
  EXPECT_EQ(sent.requests[2].operation, "clear");
  EXPECT_EQ(sent.requests[2].object_name, "");
  EXPECT_EQ(sent.requests[3].operation, "setup");
  EXPECT_EQ(sent.requests[3].object_name, "yellow");
  EXPECT_EQ(sent.requests[3].object_type, "DetectedObject");
  EXPECT_EQ(sent.requests[3].fields_json, R"({"detectionClass": "sports_ball/yellow"})");
}

TEST(ScenePanelWidget, ShowsTheRobotsAnswerAndRefusesWithoutARobot) {
  ScenePanelWidget widget;
  widget.showState(twoObjects());
  widget.objects()->selectRow(0);
  QTest::mouseClick(widget.button("unfreeze"), Qt::LeftButton);
  EXPECT_EQ(widget.status()->text(), "refused: not connected to a robot");
  widget.showEditResult(false, "unknown scene object type 'Doorr' (known: ApproachTable, CompositeFrame, Door)");
  EXPECT_EQ(widget.status()->text(),
            "refused: unknown scene object type 'Doorr' (known: ApproachTable, CompositeFrame, Door)");
  widget.showEditResult(true, "unfreeze 'door': done");
  EXPECT_EQ(widget.status()->text(), "unfreeze 'door': done");
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
