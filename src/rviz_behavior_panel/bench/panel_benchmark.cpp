// ./bench.sh panel: the UI-thread cost of one sync update of the panel for a big tree. Runs the
// real panel widget (offscreen) against a running executor, with automatic execution on so leaf
// statuses change every snapshot, and times each update: model refresh, unsaved marks, inspector,
// summary, 3D scene markers and gizmo (panel_update_ms; the scene alone: panel_scene_ms); the tree
// view's repaint (panel_paint_ms); and the whole spin that delivered the snapshot: the replica's
// merge, the update and the repaint (panel_ui_thread_ms).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <QApplication>
#include <QTimer>
#include <QTreeView>

#include <ros/ros.h>

#include <behavior_core/ros/operator_replica.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/scene_publisher.h"
#include "rviz_behavior_panel/tree_item_model.h"

using rviz_behavior_panel::BehaviorPanelWidget;

namespace {
double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()))];
}
double mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / values.size();
}
}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
  ros::init(argc, argv, "panel_benchmark", ros::init_options::AnonymousName);
  QApplication application(argc, argv);
  std::string executor = argc > 1 ? argv[1] : "/behavior_executor";
  double seconds = argc > 2 ? std::atof(argv[2]) : 5.0;

  BehaviorPanelWidget panel;
  panel.resize(600, 900);
  panel.show();
  panel.connectTo(executor);

  // rviz spins the global queue from a Qt timer on the UI thread; so does this.
  // A spin that delivered a snapshot also holds the replica's merge: that is the whole UI-thread cost.
  std::vector<double> update_ms, scene_ms, paint_ms, spin_ms;
  bool started = false;
  bool snapshot_in_spin = false;
  QTimer spinner;
  QObject::connect(&spinner, &QTimer::timeout, [&] {
    snapshot_in_spin = false;
    auto spin_start = std::chrono::steady_clock::now();
    ros::spinOnce();
    if (snapshot_in_spin)
      spin_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - spin_start).count());
  });
  spinner.start(5);

  auto begin = std::chrono::steady_clock::now();
  QObject::connect(&panel, &BehaviorPanelWidget::updated, [&] {
    if (!started) {
      // First whole tree: select a leaf (the inspector is part of the cost) and start execution.
      started = true;
      const auto& leaves = panel.replica()->replica().tree().leaves();
      if (!leaves.empty()) panel.selectNode(leaves[leaves.size() / 2]->id());
      panel.setAutomaticExecution(true);
      begin = std::chrono::steady_clock::now();
      return;
    }
    snapshot_in_spin = true;
    update_ms.push_back(panel.lastUpdateSeconds() * 1e3);
    scene_ms.push_back(panel.lastSceneSeconds() * 1e3);
    auto paint_start = std::chrono::steady_clock::now();  // inside the spin: counted there too
    panel.view()->viewport()->repaint();
    paint_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - paint_start).count());
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() > seconds) application.quit();
  });
  QTimer::singleShot(static_cast<int>((seconds + 20.0) * 1000), &application, [&] { application.quit(); });
  application.exec();

  if (update_ms.empty()) {
    std::fprintf(stderr, "no snapshots from %s\n", executor.c_str());
    return 1;
  }
  const int nodes = panel.model().rowCountTotal();
  const std::size_t markers = panel.scene() ? panel.scene()->markers().shown().size() : 0;
  std::printf("BENCH panel_update_ms nodes=%d updates=%zu p95=%.3f max=%.3f value=%.3f\n", nodes, update_ms.size(),
              percentile(update_ms, 0.95), percentile(update_ms, 1.0), mean(update_ms));
  std::printf(
      "BENCH panel_scene_ms nodes=%d markers=%zu what=markers+gizmo(part of panel_update_ms) p95=%.3f value=%.3f\n",
      nodes, markers, percentile(scene_ms, 0.95), mean(scene_ms));
  std::printf("BENCH panel_paint_ms nodes=%d p95=%.3f value=%.3f\n", nodes, percentile(paint_ms, 0.95), mean(paint_ms));
  std::printf("BENCH panel_ui_thread_ms nodes=%d what=merge+refresh+paint p95=%.3f value=%.3f\n", nodes,
              percentile(spin_ms, 0.95), mean(spin_ms));
  return 0;
}
