#pragma once
// The rviz panel: hosts a BehaviorPanelWidget and stores in the rviz config which executor it
// follows ("Executor", default /behavior_executor) and where its 3D scene goes ("Marker Topic",
// default /behavior_markers; "Gizmo Topic", default /behavior_gizmo; "Selected Goal Topic", default
// /behavior_selected_goal, the selected node's markers for the first-person overlay; empty turns one
// off). A second operator's rviz on the same master gives its panel other topics.

#include <memory>

#include <rviz/panel.h>

namespace rviz_behavior_panel {

class BehaviorPanelWidget;
class PanelTestHook;

class BehaviorPanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit BehaviorPanel(QWidget* parent = nullptr);
  ~BehaviorPanel() override;

  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private:
  void connectWidget();

  BehaviorPanelWidget* widget_;
  std::unique_ptr<PanelTestHook> test_hook_;
  QString executor_ = "/behavior_executor";
  QString marker_topic_ = "/behavior_markers";
  QString gizmo_topic_ = "/behavior_gizmo";
  QString selected_topic_ = "/behavior_selected_goal";
  bool connected_ = false;
};

}  // namespace rviz_behavior_panel
