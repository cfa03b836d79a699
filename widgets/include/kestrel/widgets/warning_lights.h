// WarningLights: the seed's three warning lights (Figure 5.18, item 3).
//   Warning — a non-critical process has a problem:            amber, flashes slowly (1 Hz);
//   Error   — a critical system has a problem:                  red, flashes at 2 Hz;
//   Fatal   — a critical system has a possibly unrecoverable fault: magenta/red, alternating
//             fast (4 Hz), never dark — so each level is a unique colour/flashing combination.
// report(level) counts a message of that level and makes its light flash; acknowledge(level)
// (or acknowledgeAll) stops the flashing — the light stays lit and the count stays. Clicking a
// light emits lightClicked(level) (the owner shows and highlights those messages) and
// acknowledges it. Info messages do not light anything.
// Flashing: a QTimer toggles the phase every kPhaseMs; setFlashTimerEnabled(false) stops it and
// advancePhase() steps it by hand, so tests see a deterministic phase. GUI thread only.
#pragma once

#include <QColor>
#include <QTimer>
#include <QWidget>
#include <array>

#include "kestrel/widgets/message_log_model.h"  // MessageLevel

namespace kestrel::widgets {

class WarningLights : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kPhaseMs = 125;   // phase step; Fatal toggles every step (4 Hz)
    static constexpr int kMinLight = 12;   // px: a light's diameter, at the least
    static constexpr int kHintLight = 36;  // ... at the preferred size
    static constexpr int kMaxLight = 48;   // ... at the most (the rest of a wide widget is label)

    explicit WarningLights(QWidget* parent = nullptr);

    // Counts one message of `level`; false (nothing changes) for Info.
    bool report(MessageLevel level);
    int count(MessageLevel level) const;
    bool flashing(MessageLevel level) const;

    // The colour the light shows now (off-phase included), for tests and accessibility.
    QColor currentColour(MessageLevel level) const;
    QRect lightRect(MessageLevel level) const;    // where the light is drawn, widget pixels
    QString lightText(MessageLevel level) const;  // its label, e.g. "Error (3)"
    // Where the label is drawn (and clipped): its slot's third of the height, right of the light.
    // The light gives way first: a narrow widget shrinks the light, not the label.
    QRect labelRect(MessageLevel level) const;

    void setFlashTimerEnabled(bool on);
    int phase() const { return phase_; }

    // Room for the widest of the three labels (in the current language and font, its count at
    // least three digits wide: "Warning (999)"), beside a light of at least kMinLight px.
    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;  // the same labels beside a light of kHintLight px

  public slots:
    void acknowledge(MessageLevel level);
    void acknowledgeAll();
    void reset();  // counts to zero, all dark
    void advancePhase();

  signals:
    void lightClicked(MessageLevel level);

  protected:
    void changeEvent(QEvent* event) override;  // language or font: the labels' room changes
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

  private:
    static int slot(MessageLevel level);  // 0 Warning, 1 Error, 2 Fatal, -1 otherwise
    QString labelFor(MessageLevel level, int count) const;
    int labelWidth() const;  // px the widest label needs (counts of at least three digits)
    std::array<int, 3> counts_{};
    std::array<bool, 3> flashing_{};
    int phase_ = 0;
    QTimer timer_;
};

}  // namespace kestrel::widgets
