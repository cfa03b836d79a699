#include "kestrel/widgets/artificial_horizon.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace kestrel::widgets {

namespace {
constexpr double kVisiblePitch = 25.0;  // degrees of pitch from the centre to the rim
constexpr int kMargin = 4;              // px around the dial

double wrap180(double a) {
    a = std::remainder(a, 360.0);
    return a <= -180.0 ? a + 360.0 : a;
}
double wrap360(double a) {
    a = std::fmod(a, 360.0);
    return a < 0 ? a + 360.0 : a;
}
}  // namespace

ArtificialHorizon::ArtificialHorizon(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Artificial horizon: roll, pitch and heading"));
}

void ArtificialHorizon::setAttitude(double roll_deg, double pitch_deg, double yaw_deg) {
    if (!std::isfinite(roll_deg) || !std::isfinite(pitch_deg) || !std::isfinite(yaw_deg)) return;
    roll_ = wrap180(roll_deg);
    pitch_ = std::clamp(pitch_deg, -90.0, 90.0);
    yaw_ = yaw_deg;
    update();
}

QPointF ArtificialHorizon::dialCentre() const {
    return {width() / 2.0, height() / 2.0};
}

double ArtificialHorizon::dialRadius() const {
    return std::max(10.0, std::min(width(), height()) / 2.0 - kMargin);
}

double ArtificialHorizon::pixelsPerDegree() const {
    return dialRadius() / kVisiblePitch;
}

QString ArtificialHorizon::headingText() const {
    const int h = static_cast<int>(std::lround(wrap360(yaw_))) % 360;
    return tr("%1°").arg(h, 3, 10, QLatin1Char('0'));
}

void ArtificialHorizon::paintEvent(QPaintEvent* /*event*/) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    p.setRenderHint(QPainter::Antialiasing);
    const QPointF c = dialCentre();
    const double r = dialRadius();
    const double ppd = pixelsPerDegree();

    QPainterPath dial;
    dial.addEllipse(c, r, r);
    p.save();
    p.setClipPath(dial);

    // Horizon: rotate by -roll (Qt's rotate is clockwise on screen), then shift down by pitch.
    p.save();
    p.translate(c);
    p.rotate(-roll_);
    p.translate(0, pitch_ * ppd);
    const double big = 4.0 * r + 90.0 * ppd;
    p.fillRect(QRectF(-big, -big, 2 * big, big), kSky);
    p.fillRect(QRectF(-big, 0, 2 * big, big), kGround);
    p.setPen(QPen(Qt::white, 2));
    p.drawLine(QPointF(-big, 0), QPointF(big, 0));

    // Pitch ladder, relative to the horizon line: +d degrees drawn d·ppd above it.
    QFont f = font();
    f.setPixelSize(std::max(8, static_cast<int>(r / 9)));
    p.setFont(f);
    for (int d = -90; d <= 90; d += 5) {
        if (d == 0) continue;
        const double y = -d * ppd;
        const bool major = d % 10 == 0;
        const double half = major ? r * 0.22 : r * 0.11;
        p.setPen(QPen(Qt::white, major ? 1.6 : 1.0));
        p.drawLine(QPointF(-half, y), QPointF(half, y));
        if (major) {
            const QString label = QString::number(std::abs(d));
            const QRectF box(half + 3, y - r / 10, r / 4, r / 5);
            p.drawText(box, Qt::AlignLeft | Qt::AlignVCenter, label);
            p.drawText(box.translated(-2 * half - r / 4 - 6, 0), Qt::AlignRight | Qt::AlignVCenter,
                       label);
        }
    }

    // Roll pointer: turns with the horizon, points at the fixed scale.
    const QPointF tri[3] = {QPointF(0, -r * 0.84 - pitch_ * ppd),
                            QPointF(-r * 0.05, -r * 0.74 - pitch_ * ppd),
                            QPointF(r * 0.05, -r * 0.74 - pitch_ * ppd)};
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::white);
    p.drawPolygon(tri, 3);
    p.restore();

    // Fixed roll scale: arc and ticks at 0, ±10, ±20, ±30, ±45, ±60°.
    p.save();
    p.translate(c);
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(Qt::NoBrush);
    const QRectF arc(-r * 0.86, -r * 0.86, r * 1.72, r * 1.72);
    p.drawArc(arc, (90 - 60) * 16, 120 * 16);
    for (int a : {-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60}) {
        p.save();
        p.rotate(a);
        const double len = (a == 0 || std::abs(a) == 30 || std::abs(a) == 60) ? 0.12 : 0.07;
        p.drawLine(QPointF(0, -r * 0.86), QPointF(0, -r * (0.86 + len)));
        p.restore();
    }

    // Fixed aircraft symbol: wings and a centre dot.
    p.setPen(QPen(QColor(255, 200, 0), 3, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(QPointF(-r * 0.45, 0), QPointF(-r * 0.15, 0));
    p.drawLine(QPointF(-r * 0.15, 0), QPointF(-r * 0.08, r * 0.06));
    p.drawLine(QPointF(r * 0.45, 0), QPointF(r * 0.15, 0));
    p.drawLine(QPointF(r * 0.15, 0), QPointF(r * 0.08, r * 0.06));
    p.setBrush(QColor(255, 200, 0));
    p.drawEllipse(QPointF(0, 0), 2.5, 2.5);
    p.restore();

    // Heading tape along the bottom: r/60 px per degree, ticks every 10°, labels every 30°.
    const double tape_h = r * 0.2;
    const QRectF tape(c.x() - r * 0.6, c.y() + r - tape_h - r * 0.05, r * 1.2, tape_h);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 150));
    p.drawRect(tape);
    const double tppd = r / 60.0;
    p.setPen(QPen(Qt::white, 1));
    QFont tf = font();
    tf.setPixelSize(std::max(7, static_cast<int>(tape_h * 0.45)));
    p.setFont(tf);
    const double yaw = wrap360(yaw_);
    for (int k = static_cast<int>(std::floor((yaw - 40) / 10.0)) * 10; k <= yaw + 40; k += 10) {
        const double x = c.x() - (k - yaw) * tppd;  // higher yaw lies to the left
        if (x < tape.left() || x > tape.right()) continue;
        p.drawLine(QPointF(x, tape.top()), QPointF(x, tape.top() + tape_h * 0.3));
        if (k % 30 == 0) {
            const int label = ((k % 360) + 360) % 360;
            p.drawText(QRectF(x - 20, tape.top() + tape_h * 0.3, 40, tape_h * 0.7), Qt::AlignCenter,
                       QString::number(label));
        }
    }
    p.restore();

    // Boxed heading readout above the tape.
    const QString text = headingText();
    const QFontMetrics fm(tf);
    const QRectF box(c.x() - fm.horizontalAdvance(text) / 2.0 - 4, tape.top() - fm.height() - 4,
                     fm.horizontalAdvance(text) + 8, fm.height() + 2);
    p.setFont(tf);
    p.setPen(QPen(Qt::white, 1));
    p.setBrush(Qt::black);
    p.drawRect(box);
    p.drawText(box, Qt::AlignCenter, text);

    // Bezel.
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(palette().windowText().color(), 2));
    p.drawEllipse(c, r, r);
}

}  // namespace kestrel::widgets
