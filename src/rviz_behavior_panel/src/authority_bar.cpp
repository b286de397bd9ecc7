#include "rviz_behavior_panel/authority_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace rviz_behavior_panel {

AuthorityBar::AuthorityBar(QWidget* parent)
    : QWidget(parent),
      holder_(new QLabel(this)),
      reason_(new QLineEdit(this)),
      take_over_(new QPushButton("Take over", this)),
      release_(new QPushButton("Release", this)) {
  holder_->setObjectName("authority_holder");
  holder_->setTextFormat(Qt::PlainText);
  reason_->setObjectName("authority_reason");
  reason_->setPlaceholderText("reason to take over");
  reason_->setMinimumWidth(140);
  take_over_->setObjectName("take_over");
  take_over_->setToolTip("Take the authority lease from its holder; the reason is logged and shown to them");
  take_over_->setAutoDefault(false);
  release_->setObjectName("release_authority");
  release_->setToolTip("Give the authority lease back, so another operator may edit");
  release_->setAutoDefault(false);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(3);
  layout->addWidget(holder_, 1);
  layout->addWidget(reason_);
  layout->addWidget(take_over_);
  layout->addWidget(release_);
  connect(take_over_, &QPushButton::clicked, this, [this] { emit takeOverRequested(reason_->text()); });
  connect(release_, &QPushButton::clicked, this, &AuthorityBar::releaseRequested);
  showState("", "", 0.0, "");
}

void AuthorityBar::showState(const std::string& holder, const std::string& me, double expires_in,
                             const std::string& last_event) {
  const bool mine = !holder.empty() && holder == me;
  std::string text;
  if (holder.empty())
    text = "Authority: free (your first edit takes it)";
  else if (mine)
    text = "Authority: you (" + me + ")";
  else
    text = "Authority: '" + holder + "' (you watch)";
  holder_->setText(QString::fromStdString(text));
  std::string tip = holder.empty() ? ""
                                   : "expires in " + std::to_string(static_cast<int>(expires_in + 0.5)) +
                                         " s unless its holder renews it or edits";
  if (!last_event.empty()) tip += (tip.empty() ? "" : "\n") + ("last: " + last_event);
  holder_->setToolTip(QString::fromStdString(tip));
  holder_->setStyleSheet(mine || holder.empty() ? "QLabel { color: #205020; }"
                                                : "QLabel { color: #b00000; font-weight: bold; }");
  take_over_->setEnabled(!mine);
  reason_->setEnabled(!mine);
  release_->setEnabled(mine);
}

QString AuthorityBar::text() const { return holder_->text(); }

}  // namespace rviz_behavior_panel
