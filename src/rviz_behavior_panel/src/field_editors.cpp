// The concrete editors behind createFieldEditor(), one per FieldKind. Each connects its widget's
// "edit finished" signal (not every keystroke) to FieldEditor::commit().
#include <cmath>
#include <limits>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>

#include <nlohmann/json.hpp>

#include "rviz_behavior_panel/field_editor.h"

namespace rviz_behavior_panel {

using behavior_core::FieldKind;
using behavior_core::FieldSpec;
using behavior_core::Unit;
using nlohmann::json;

namespace {

json parse(const std::string& text) { return json::parse(text, nullptr, false); }

QHBoxLayout* tightLayout(QWidget* owner) {
  auto* layout = new QHBoxLayout(owner);
  layout->setContentsMargins(0, 0, 0, 0);
  return layout;
}

const char* suffix(Unit unit) {
  switch (unit) {
    case Unit::Meters: return " m";
    case Unit::Degrees: return " °";
    case Unit::Seconds: return " s";
    case Unit::MetersPerSecond: return " m/s";
    case Unit::DegreesPerSecond: return " °/s";
    case Unit::Newtons: return " N";
    case Unit::Ratio:
    case Unit::None: break;
  }
  return "";
}

// Matches the rounding of files, so the editor never shows digits a save would drop.
int decimals(Unit unit) {
  switch (unit) {
    case Unit::Meters: return 3;
    case Unit::Degrees: return 2;
    case Unit::Seconds: return 3;
    default: return 4;
  }
}

class BooleanEditor : public FieldEditor {
 public:
  BooleanEditor(const FieldSpec& spec, QWidget* parent) : FieldEditor(spec, parent), box_(new QCheckBox(this)) {
    tightLayout(this)->addWidget(box_);
    connect(box_, &QCheckBox::toggled, this, [this] { commit(); });
  }
  std::string valueJson() const override { return box_->isChecked() ? "true" : "false"; }

 protected:
  void setValue(const std::string& value) override {
    QSignalBlocker block(box_);
    box_->setChecked(parse(value) == true);
  }

 private:
  QCheckBox* box_;
};

class NumberEditor : public FieldEditor {
 public:
  NumberEditor(const FieldSpec& spec, QWidget* parent)
      : FieldEditor(spec, parent), integer_(spec.kind == FieldKind::Integer), box_(new QDoubleSpinBox(this)) {
    tightLayout(this)->addWidget(box_);
    const double wide = 1e9;
    box_->setRange(spec.minimum.value_or(-wide), spec.maximum.value_or(wide));
    box_->setDecimals(integer_ ? 0 : decimals(spec.unit));
    box_->setSingleStep(integer_ ? 1.0 : spec.unit == Unit::Degrees ? 1.0 : 0.01);
    box_->setSuffix(QString::fromUtf8(suffix(spec.unit)));
    box_->setKeyboardTracking(false);  // valueChanged on Enter, arrows and focus loss, not per key
    connect(box_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { commit(); });
  }
  std::string valueJson() const override {
    if (integer_) return json(static_cast<long long>(std::llround(box_->value()))).dump();
    return json(box_->value()).dump();
  }

 protected:
  void setValue(const std::string& value) override {
    json parsed = parse(value);
    if (!parsed.is_number()) return;
    QSignalBlocker block(box_);
    box_->setValue(parsed.get<double>());
  }

 private:
  bool integer_;
  QDoubleSpinBox* box_;
};

// A combo box holding a text value; the two editors below differ in what it offers.
class ComboBoxEditor : public FieldEditor {
 public:
  ComboBoxEditor(const FieldSpec& spec, QWidget* parent) : FieldEditor(spec, parent), box_(new QComboBox(this)) {
    tightLayout(this)->addWidget(box_);
    connect(box_, qOverload<int>(&QComboBox::activated), this, [this] { commit(); });
  }
  std::string valueJson() const override { return json(box_->currentText().toStdString()).dump(); }

 protected:
  void setValue(const std::string& value) override {
    json parsed = parse(value);
    if (!parsed.is_string()) return;
    QSignalBlocker block(box_);
    box_->setCurrentText(QString::fromStdString(parsed.get<std::string>()));
  }

  QComboBox* box_;
};

class ChoiceEditor : public ComboBoxEditor {
 public:
  ChoiceEditor(const FieldSpec& spec, QWidget* parent) : ComboBoxEditor(spec, parent) {
    for (const auto& choice : spec.choices) box_->addItem(QString::fromStdString(choice));
  }
};

// Names of other nodes or frames: free text with the tree's (or tf's) names offered.
class NameEditor : public ComboBoxEditor {
 public:
  NameEditor(const FieldSpec& spec, QWidget* parent) : ComboBoxEditor(spec, parent) {
    box_->setEditable(true);
    box_->setInsertPolicy(QComboBox::NoInsert);
    connect(box_->lineEdit(), &QLineEdit::editingFinished, this, [this] { commit(); });
  }
  void setSuggestions(const std::vector<std::string>& suggestions) override {
    QStringList items;
    for (const auto& suggestion : suggestions) items << QString::fromStdString(suggestion);
    QStringList current;
    for (int i = 0; i < box_->count(); ++i) current << box_->itemText(i);
    if (items == current) return;
    QSignalBlocker block(box_);
    QString text = box_->currentText();
    box_->clear();
    box_->addItems(items);
    box_->setCurrentText(text);
  }
};

class TextEditor : public FieldEditor {
 public:
  TextEditor(const FieldSpec& spec, QWidget* parent) : FieldEditor(spec, parent), line_(new QLineEdit(this)) {
    tightLayout(this)->addWidget(line_);
    connect(line_, &QLineEdit::editingFinished, this, [this] { commit(); });
  }
  std::string valueJson() const override { return json(line_->text().toStdString()).dump(); }

 protected:
  void setValue(const std::string& value) override {
    json parsed = parse(value);
    QSignalBlocker block(line_);
    line_->setText(QString::fromStdString(parsed.is_string() ? parsed.get<std::string>() : value));
  }

 private:
  QLineEdit* line_;
};

// "0.1, 0.2, 0.3" in the editor, a JSON array on the wire.
class NumberListEditor : public FieldEditor {
 public:
  NumberListEditor(const FieldSpec& spec, QWidget* parent) : FieldEditor(spec, parent), line_(new QLineEdit(this)) {
    tightLayout(this)->addWidget(line_);
    line_->setPlaceholderText("comma-separated numbers");
    connect(line_, &QLineEdit::editingFinished, this, [this] { commit(); });
  }
  std::string valueJson() const override {
    json list = json::array();
    for (const QString& part : line_->text().split(',', Qt::SkipEmptyParts)) {
      bool ok = false;
      double value = part.trimmed().toDouble(&ok);
      if (ok) list.push_back(value);
    }
    return list.dump();
  }

 protected:
  void setValue(const std::string& value) override {
    json parsed = parse(value);
    if (!parsed.is_array()) return;
    QStringList parts;
    for (const auto& item : parsed)
      if (item.is_number()) parts << QString::number(item.get<double>());
    QSignalBlocker block(line_);
    line_->setText(parts.join(", "));
  }

 private:
  QLineEdit* line_;
};

// A list of records (footsteps) as compact JSON; only a JSON array is sent, so a typo is not a write.
class RecordListEditor : public FieldEditor {
 public:
  RecordListEditor(const FieldSpec& spec, QWidget* parent) : FieldEditor(spec, parent), line_(new QLineEdit(this)) {
    tightLayout(this)->addWidget(line_);
    QStringList columns;
    for (const auto& column : spec.columns) columns << QString::fromStdString(column.name);
    line_->setToolTip("[{" + columns.join(", ") + "}, ...] as JSON");
    connect(line_, &QLineEdit::editingFinished, this, [this] {
      const bool valid = parse(line_->text().toStdString()).is_array();
      line_->setStyleSheet(valid ? "" : "QLineEdit { color: #b00000; }");
      if (valid) commit();
    });
  }
  std::string valueJson() const override { return parse(line_->text().toStdString()).dump(); }

 protected:
  void setValue(const std::string& value) override {
    QSignalBlocker block(line_);
    line_->setStyleSheet("");
    line_->setText(QString::fromStdString(parse(value).dump()));
  }

 private:
  QLineEdit* line_;
};

}  // namespace

FieldEditor* createFieldEditor(const FieldSpec& spec, QWidget* parent) {
  switch (spec.kind) {
    case FieldKind::Boolean: return new BooleanEditor(spec, parent);
    case FieldKind::Integer:
    case FieldKind::Number: return new NumberEditor(spec, parent);
    case FieldKind::Choice: return new ChoiceEditor(spec, parent);
    case FieldKind::NodeReference:
    case FieldKind::FrameName: return new NameEditor(spec, parent);
    case FieldKind::NumberList: return new NumberListEditor(spec, parent);
    case FieldKind::RecordList: return new RecordListEditor(spec, parent);
    case FieldKind::Text: break;
  }
  return new TextEditor(spec, parent);
}

}  // namespace rviz_behavior_panel
