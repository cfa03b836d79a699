// The station's Help pages: the keyboard shortcuts (read from the window's actions, so the list
// cannot drift from the real shortcuts) and the gamepad layout, drawn with QPainter
// (GamepadLayoutPicture) next to a table of the same mapping. GUI thread only.
#pragma once

#include <QDialog>
#include <QWidget>

class QTableWidget;

namespace kestrel::station {

// Every action of `window` that has a shortcut: its text (without '&') and the key sequence.
QList<QPair<QString, QString>> shortcutList(const QWidget* window);

class ShortcutsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit ShortcutsDialog(const QWidget* window, QWidget* parent = nullptr);
    QTableWidget* table() const { return table_; }

  private:
    QTableWidget* table_;
};

// A drawing of the pad with each control labelled (the layout in gamepad.h).
class GamepadLayoutPicture : public QWidget {
    Q_OBJECT
  public:
    explicit GamepadLayoutPicture(QWidget* parent = nullptr);
    QSize sizeHint() const override { return {640, 360}; }

    // (control, function) in the order drawn; translated.
    static QList<QPair<QString, QString>> mapping();

  protected:
    void paintEvent(QPaintEvent* event) override;
};

class GamepadHelpDialog : public QDialog {
    Q_OBJECT
  public:
    explicit GamepadHelpDialog(QWidget* parent = nullptr);
};

}  // namespace kestrel::station
