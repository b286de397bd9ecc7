#pragma once
// The rviz replay panel (rviz_behavior_panel/Replay): a ReplayPanelWidget on the player of
// `behavior_cli replay BAG` ("Replay Namespace" in the rviz config, default /replay), the replayed
// tree's markers on "Marker Topic" (default /replay/behavior_markers). Show the replayed robot and
// scene with displays on <ns>/tf (launch/replay.launch starts rviz with /tf remapped there).

#include <rviz/panel.h>

namespace rviz_behavior_panel {

class ReplayPanelWidget;

class ReplayPanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit ReplayPanel(QWidget* parent = nullptr);

  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private:
  void connectWidget();

  ReplayPanelWidget* widget_;
  QString namespace_ = "/replay";
  QString marker_topic_ = "/replay/behavior_markers";
  bool connected_ = false;
};

}  // namespace rviz_behavior_panel
