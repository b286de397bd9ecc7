#pragma once
// The rviz panel: hosts a BehaviorPanelWidget and stores which executor it follows in the rviz
// config ("Executor", default /behavior_executor).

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
  BehaviorPanelWidget* widget_;
  std::unique_ptr<PanelTestHook> test_hook_;
  QString executor_ = "/behavior_executor";
  bool initialized_ = false;
};

}  // namespace rviz_behavior_panel
