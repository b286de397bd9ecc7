#pragma once
// Who may edit the robot: the holder of its authority lease (behavior_core OperatorAuthority), shown
// as one line, with a reason field and "Take over" / "Release" buttons. The bar only shows and emits
// intents; the panel turns them into the replica's authority calls. Object names let tests click.

#include <string>

#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;

namespace rviz_behavior_panel {

class AuthorityBar : public QWidget {
  Q_OBJECT
 public:
  explicit AuthorityBar(QWidget* parent = nullptr);

  // holder "" is a free lease; me is this panel's operator id.
  void showState(const std::string& holder, const std::string& me, double expires_in, const std::string& last_event);
  QString text() const;

 signals:
  void takeOverRequested(QString reason);
  void releaseRequested();

 private:
  QLabel* holder_;
  QLineEdit* reason_;
  QPushButton* take_over_;
  QPushButton* release_;
};

}  // namespace rviz_behavior_panel
