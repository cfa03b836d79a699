// ConnectionIndicator: a small view of the link state — a coloured dot and a sentence
// ("Connected as pilot", "Reconnecting in 3 s", "Failed: <reason>", "Replay: <log>"). It only
// displays what it is told; the countdown of "Reconnecting in N s" is run here (a 250 ms view
// timer) so the owner sets the state once per attempt. Retranslates itself on
// QEvent::LanguageChange. GUI thread only.
#pragma once

#include <QColor>
#include <QDeadlineTimer>
#include <QString>
#include <QTimer>
#include <QWidget>

class QLabel;

namespace kestrel::widgets {

class ConnectionIndicator : public QWidget {
    Q_OBJECT
  public:
    // Replay: a recorded flight is played back; no vehicle is connected.
    enum class State {
        Disconnected,
        Connecting,
        Authenticating,
        Connected,
        Reconnecting,
        Failed,
        Replay
    };
    Q_ENUM(State)

    explicit ConnectionIndicator(QWidget* parent = nullptr);

    // `detail`: for Connected the role ("pilot"), for Failed the reason, for Replay what is
    // replayed (the log's name), else optional extra text.
    // `retry_in_ms` >= 0 shows a countdown to the next attempt (Reconnecting, Failed).
    void setState(State state, const QString& detail = {}, int retry_in_ms = -1);

    State state() const { return state_; }
    QString text() const;   // the sentence currently shown
    QColor colour() const;  // the dot's colour for the current state

    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    void refresh();

    State state_ = State::Disconnected;
    QString detail_;
    bool counting_ = false;
    QDeadlineTimer retry_deadline_;
    QTimer tick_;
    QLabel* label_ = nullptr;
};

}  // namespace kestrel::widgets
