#pragma once
// Structure editing: add a node of any registered type (the menu lists the plugin registry, so a
// third-party type shows up without panel changes), insert a behavior file, delete, reorder, move
// into the previous sibling or out of the parent, copy and paste, mirror left/right. Emits intents only.

#include <string>
#include <vector>

#include <QWidget>

class QMenu;

namespace rviz_behavior_panel {

enum class MoveDirection { Up, Down, Indent, Outdent };

class StructureToolbar : public QWidget {
  Q_OBJECT
 public:
  explicit StructureToolbar(QWidget* parent = nullptr);

  void setNodeTypes(const std::vector<std::string>& types);
  void setBehaviorFiles(const std::vector<std::string>& files);

 signals:
  void addRequested(QString type);
  void insertFileMenuAboutToShow();
  void insertFileRequested(QString file);
  void deleteRequested();
  void moveRequested(int direction);  // a MoveDirection
  void copyRequested();
  void pasteRequested();
  void mirrorRequested();

 private:
  QMenu* add_menu_;
  QMenu* file_menu_;
};

}  // namespace rviz_behavior_panel
