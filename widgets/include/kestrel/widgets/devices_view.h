// DevicesView: the vehicle's sensor devices (a DeviceTableModel it owns) as a table, with a status
// line above it and the actuator line under it. A dumb view: it shows what the model holds and
// knows nothing of how it is fed.
//
// - Status line: how current the table is — Live ("%n device(s), updated every second while
//   this panel is open"), Waiting for the first report, Stale ("No report for %1 s: the values
//   are old", rows grey), Disconnected ("Not connected", rows grey) — then the model's note.
// - An empty table while Live says why in place of the rows: a vehicle without device components
//   (the simulator in process reports none).
// - Actuator line: "Actuator <name>: <state>", and the detail when not ok; coloured like a state
//   (grey when not Live); hidden while no actuator was reported.
// Retranslates itself on QEvent::LanguageChange. GUI thread only.
#pragma once

#include <QWidget>

class QLabel;
class QTableView;

namespace kestrel::widgets {

class DeviceTableModel;

class DevicesView : public QWidget {
    Q_OBJECT
  public:
    explicit DevicesView(QWidget* parent = nullptr);

    DeviceTableModel& model() const { return *model_; }
    QTableView* table() const { return table_; }

    // What the labels show now (for tests and accessibility).
    QString statusText() const;
    QString hintText() const;  // "" while the table has rows or is not Live
    QString actuatorText() const;
    bool hintVisible() const;

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void refresh();

    DeviceTableModel* model_ = nullptr;
    QLabel* status_ = nullptr;
    QTableView* table_ = nullptr;
    QLabel* hint_ = nullptr;
    QLabel* actuator_ = nullptr;
};

}  // namespace kestrel::widgets
