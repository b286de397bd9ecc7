#include "rviz_behavior_panel/scene_panel_widget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace rviz_behavior_panel {

namespace {
QTableWidget* table(const QStringList& columns, QWidget* parent) {
  auto* t = new QTableWidget(0, columns.size(), parent);
  t->setHorizontalHeaderLabels(columns);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  t->verticalHeader()->setVisible(false);
  t->horizontalHeader()->setStretchLastSection(true);
  return t;
}

void setCell(QTableWidget* t, int row, int column, const QString& text) {
  auto* item = t->item(row, column);
  if (item == nullptr) t->setItem(row, column, item = new QTableWidgetItem);
  item->setText(text);
}

QString seconds(double s) { return s < 0 ? QString("-") : QString::number(s, 'f', 1); }
}  // namespace

ScenePanelWidget::ScenePanelWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  header_ = new QLabel("Scene: not connected", this);
  layout->addWidget(header_);
  objects_ = table({"Object", "Type", "State", "Age (s)"}, this);
  layout->addWidget(objects_, 1);
  auto* object_buttons = new QHBoxLayout;
  freeze_ = new QPushButton("Freeze", this);
  unfreeze_ = new QPushButton("Unfreeze", this);
  delete_ = new QPushButton("Delete", this);
  clear_ = new QPushButton("Clear scene", this);
  for (auto* b : {freeze_, unfreeze_, delete_, clear_}) object_buttons->addWidget(b);
  layout->addLayout(object_buttons);
  auto* setup_row = new QHBoxLayout;
  setup_name_ = new QLineEdit(this);
  setup_name_->setPlaceholderText("name");
  setup_type_ = new QComboBox(this);
  setup_type_->setEditable(true);  // a third party's object type is typed in
  setup_type_->addItems({"DetectedObject", "Door", "ApproachTable", "CompositeFrame"});
  setup_fields_ = new QLineEdit(this);
  setup_fields_->setPlaceholderText(R"({"detectionClass": "sports_ball/yellow"})");
  setup_ = new QPushButton("Set up", this);
  setup_row->addWidget(setup_name_);
  setup_row->addWidget(setup_type_);
  setup_row->addWidget(setup_fields_, 1);
  setup_row->addWidget(setup_);
  layout->addLayout(setup_row);
  detections_ = table({"Id", "Class", "Stable", "Confidence", "Age (s)", "Last seen (s)"}, this);
  layout->addWidget(detections_, 1);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);

  connect(setup_, &QPushButton::clicked, this, [this] { send("setup"); });
  connect(freeze_, &QPushButton::clicked, this, [this] { send("freeze"); });
  connect(unfreeze_, &QPushButton::clicked, this, [this] { send("unfreeze"); });
  connect(delete_, &QPushButton::clicked, this, [this] { send("delete"); });
  connect(clear_, &QPushButton::clicked, this, [this] { send("clear"); });
}

QPushButton* ScenePanelWidget::button(const QString& operation) const {
  if (operation == "setup") return setup_;
  if (operation == "freeze") return freeze_;
  if (operation == "unfreeze") return unfreeze_;
  if (operation == "delete") return delete_;
  if (operation == "clear") return clear_;
  return nullptr;
}

void ScenePanelWidget::setSource(const QString& executor) { header_->setText("Scene of " + executor); }

void ScenePanelWidget::showState(const behavior_msgs::SceneState& state) {
  const QString selected = selectedObject();
  objects_->setRowCount(static_cast<int>(state.objects.size()));
  for (int row = 0; row < objects_->rowCount(); ++row) {
    const auto& o = state.objects[row];
    setCell(objects_, row, 0, QString::fromStdString(o.name));
    setCell(objects_, row, 1, QString::fromStdString(o.type));
    QString ready = o.ready ? "ready" : QString::fromStdString(o.reason);
    if (!o.summary.empty()) ready += ": " + QString::fromStdString(o.summary);
    setCell(objects_, row, 2, o.frozen ? "frozen, " + ready : ready);
    setCell(objects_, row, 3, seconds(o.age));
    objects_->item(row, 2)->setForeground(o.ready ? palette().text() : QBrush(Qt::red));
    if (QString::fromStdString(o.name) == selected) objects_->selectRow(row);  // keep it across updates
  }
  detections_->setRowCount(static_cast<int>(state.detections.size()));
  for (int row = 0; row < detections_->rowCount(); ++row) {
    const auto& d = state.detections[row];
    setCell(detections_, row, 0, QString::number(d.id));
    setCell(detections_, row, 1, QString::fromStdString(d.class_name));
    setCell(detections_, row, 2, d.stable ? "stable" : "unstable");
    setCell(detections_, row, 3, QString::number(d.confidence, 'f', 2));
    setCell(detections_, row, 4, seconds(d.age));
    setCell(detections_, row, 5, seconds(d.last_seen_age));
  }
}

void ScenePanelWidget::showEditResult(bool success, const QString& message) {
  status_->setText(success ? message : "refused: " + message);
  status_->setStyleSheet(success ? "" : "color: red");
}

QString ScenePanelWidget::selectedObject() const {
  const auto rows = objects_->selectionModel()->selectedRows();
  if (rows.isEmpty() || objects_->item(rows.front().row(), 0) == nullptr) return "";
  return objects_->item(rows.front().row(), 0)->text();
}

void ScenePanelWidget::send(const std::string& operation) {
  behavior_msgs::EditScene::Request request;
  request.operation = operation;
  if (operation == "setup") {
    request.object_name = setup_name_->text().trimmed().toStdString();
    request.object_type = setup_type_->currentText().trimmed().toStdString();
    request.fields_json = setup_fields_->text().trimmed().toStdString();
  } else if (operation != "clear") {
    request.object_name = selectedObject().toStdString();
    if (request.object_name.empty()) {
      showEditResult(false, "select an object first");
      return;
    }
  }
  if (!sender_) {
    showEditResult(false, "not connected to a robot");
    return;
  }
  status_->setText(QString::fromStdString(operation) + "...");
  status_->setStyleSheet("");
  sender_(request);
}

}  // namespace rviz_behavior_panel
