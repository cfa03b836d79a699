// ArtificialHorizon: the seed's attitude instrument (Figure 5.18, item 1), QPainter-drawn.
//
// Input: setAttitude(roll_deg, pitch_deg, yaw_deg) in the AVIATION convention —
//   roll  > 0: right wing down  → the horizon rotates ANTICLOCKWISE on screen;
//   pitch > 0: nose up          → the horizon moves DOWN (more sky);
//   yaw: the world-frame yaw of RLLC's TEL (anticlockwise from +x seen from above, degrees).
// NOTE: the onboard simulator uses pitch > 0 = nose DOWN (onboard/sensors frames.h); the owner
// negates pitch before calling setAttitude. Roll agrees (positive lifts the left side).
//
// Scale: the instrument is the largest centred square; R = its half side minus a margin. The
// pitch ladder moves pixelsPerDegree() = R / 25 px per degree (±25° of pitch fit inside the dial),
// with lines every 5° (short) and 10° (long, labelled). Roll arc: fixed ticks at 0, ±10, ±20,
// ±30, ±45, ±60°, a pointer that turns with the horizon. The aircraft symbol is fixed at the
// centre. Heading: a tape along the bottom (numbers decrease to the right, since turning right
// lowers an anticlockwise yaw) and a boxed readout of yaw wrapped into [0, 360).
// GUI thread only. Values outside ±180° (roll) / ±90° (pitch) are wrapped / clamped.
#pragma once

#include <QColor>
#include <QWidget>

namespace kestrel::widgets {

class ArtificialHorizon : public QWidget {
    Q_OBJECT
  public:
    static inline const QColor kSky{48, 128, 216};
    static inline const QColor kGround{140, 88, 40};

    explicit ArtificialHorizon(QWidget* parent = nullptr);

    double roll() const { return roll_; }
    double pitch() const { return pitch_; }
    double yaw() const { return yaw_; }

    double pixelsPerDegree() const;  // current pitch scale
    QPointF dialCentre() const;      // centre of the instrument, widget pixels
    double dialRadius() const;       // R, widget pixels
    QString headingText() const;     // the boxed readout, e.g. "045°"

    QSize sizeHint() const override { return {220, 220}; }
    QSize minimumSizeHint() const override { return {120, 120}; }

  public slots:
    void setAttitude(double roll_deg, double pitch_deg, double yaw_deg);

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    double roll_ = 0, pitch_ = 0, yaw_ = 0;
};

}  // namespace kestrel::widgets
