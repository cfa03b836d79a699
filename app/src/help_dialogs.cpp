#include "kestrel/station/help_dialogs.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QTableWidget>
#include <QVBoxLayout>

namespace kestrel::station {

QList<QPair<QString, QString>> shortcutList(const QWidget* window) {
    QList<QPair<QString, QString>> rows;
    const auto add = [&rows](const QAction* a) {
        if (a->shortcut().isEmpty() || a->text().isEmpty()) return;
        QString text = a->text();
        text.remove(QLatin1Char('&'));
        text.remove(QStringLiteral("…"));
        rows.append({text, a->shortcut().toString(QKeySequence::NativeText)});
    };
    for (const QAction* a : window->actions())
        add(a);
    // Menu entries (Quit, Help) live in the menus, not on the window itself.
    for (const QAction* a : window->findChildren<QAction*>()) {
        if (!window->actions().contains(const_cast<QAction*>(a))) add(a);
    }
    return rows;
}

ShortcutsDialog::ShortcutsDialog(const QWidget* window, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Keyboard shortcuts"));
    const auto rows = shortcutList(window);
    table_ = new QTableWidget(static_cast<int>(rows.size()), 2, this);
    table_->setHorizontalHeaderLabels({tr("Command"), tr("Key")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    for (int r = 0; r < rows.size(); ++r) {
        table_->setItem(r, 0, new QTableWidgetItem(rows[r].first));
        table_->setItem(r, 1, new QTableWidgetItem(rows[r].second));
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setStretchLastSection(true);
    auto* note = new QLabel(
        tr("Letter keys act when the RLLC command line does not have the focus. The emergency "
           "stop needs two presses of F12 within 3 s."),
        this);
    note->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addWidget(note);
    layout->addWidget(buttons);
    resize(480, 420);
}

GamepadLayoutPicture::GamepadLayoutPicture(QWidget* parent) : QWidget(parent) {
    setMinimumSize(560, 320);
}

QList<QPair<QString, QString>> GamepadLayoutPicture::mapping() {
    return {
        {tr("Left stick"), tr("forward/back, left/right (velocity)")},
        {tr("Right stick"), tr("climb/descend, yaw left/right")},
        {tr("Y"), tr("take off")},
        {tr("B"), tr("land")},
        {tr("A"), tr("hold")},
        {tr("X"), tr("switch velocity/position control")},
        {tr("D-pad ◀ ▶"), tr("rotate 90° left/right")},
        {tr("D-pad ▲ ▼"), tr("height ±0.25 m")},
        {tr("LB + RB + Start (1 s)"), tr("EMERGENCY STOP")},
    };
}

void GamepadLayoutPicture::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().window());
    // The pad in a 640 × 360 design box, scaled to fit and centred.
    const double scale = std::min(width() / 640.0, height() / 360.0);
    p.translate((width() - 640 * scale) / 2, (height() - 360 * scale) / 2);
    p.scale(scale, scale);

    QPainterPath centre, left_grip, right_grip;
    centre.addRoundedRect(QRectF(170, 90, 300, 150), 70, 70);
    left_grip.addEllipse(QRectF(150, 150, 120, 150));
    right_grip.addEllipse(QRectF(370, 150, 120, 150));
    p.setPen(QPen(QColor(60, 60, 60), 2));
    p.setBrush(QColor(200, 200, 205));
    p.drawPath(centre.united(left_grip).united(right_grip));

    // Shoulders.
    p.setBrush(QColor(150, 150, 160));
    p.drawRoundedRect(QRectF(185, 70, 80, 22), 8, 8);
    p.drawRoundedRect(QRectF(375, 70, 80, 22), 8, 8);
    // Sticks.
    p.setBrush(QColor(70, 70, 75));
    p.drawEllipse(QPointF(235, 150), 24, 24);
    p.drawEllipse(QPointF(380, 210), 24, 24);
    // D-pad.
    p.setBrush(QColor(90, 90, 95));
    p.drawRect(QRectF(250, 195, 16, 48));
    p.drawRect(QRectF(234, 211, 48, 16));
    // Face buttons: Y north, B east, A south, X west.
    const struct {
        QPointF at;
        QColor colour;
        const char* letter;
    } face[] = {{{410, 125}, QColor(230, 190, 0), "Y"},
                {{432, 147}, QColor(210, 40, 40), "B"},
                {{410, 169}, QColor(40, 160, 40), "A"},
                {{388, 147}, QColor(40, 90, 210), "X"}};
    QFont f = font();
    f.setBold(true);
    p.setFont(f);
    for (const auto& b : face) {
        p.setBrush(b.colour);
        p.drawEllipse(b.at, 11, 11);
        p.drawText(QRectF(b.at.x() - 11, b.at.y() - 11, 22, 22), Qt::AlignCenter,
                   QLatin1String(b.letter));
    }
    // Start, and the names of the chord's buttons.
    p.setBrush(QColor(90, 90, 95));
    p.drawRoundedRect(QRectF(330, 140, 22, 12), 5, 5);
    p.drawText(QRectF(185, 70, 80, 22), Qt::AlignCenter, QStringLiteral("LB"));
    p.drawText(QRectF(375, 70, 80, 22), Qt::AlignCenter, QStringLiteral("RB"));
    p.drawText(QRectF(316, 152, 50, 16), Qt::AlignCenter, QStringLiteral("Start"));

    // Labels with leader lines: (anchor on the pad, label position, alignment).
    const auto rows = mapping();
    const struct {
        QPointF anchor;
        QPointF label;
        bool left;
    } where[] = {
        {{235, 150}, {10, 150}, true},   {{380, 210}, {630, 300}, false},
        {{410, 125}, {630, 60}, false},  {{432, 147}, {630, 120}, false},
        {{410, 169}, {630, 180}, false}, {{388, 147}, {630, 240}, false},
        {{240, 219}, {10, 250}, true},   {{258, 200}, {10, 200}, true},
        {{225, 70}, {10, 40}, true},
    };
    QFont small = font();
    small.setPointSizeF(font().pointSizeF() * 0.9);
    p.setFont(small);
    for (int i = 0; i < rows.size() && i < static_cast<int>(std::size(where)); ++i) {
        const auto& w = where[i];
        const bool estop = i == rows.size() - 1;
        p.setPen(QPen(estop ? QColor(200, 0, 0) : QColor(40, 40, 40), 1));
        const QPointF end(w.left ? w.label.x() + 140 : w.label.x() - 140, w.label.y());
        p.drawLine(w.anchor, end);
        const QRectF box(w.left ? w.label.x() : w.label.x() - 138, w.label.y() - 26, 138, 24);
        p.drawText(box, (w.left ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignBottom, rows[i].first);
        const QRectF box2(box.x(), w.label.y() + 1, 138, 24);
        p.drawText(box2,
                   (w.left ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignTop | Qt::TextWordWrap,
                   rows[i].second);
    }
}

GamepadHelpDialog::GamepadHelpDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Gamepad layout"));
    auto* picture = new GamepadLayoutPicture(this);
    const auto rows = GamepadLayoutPicture::mapping();
    auto* table = new QTableWidget(static_cast<int>(rows.size()), 2, this);
    table->setHorizontalHeaderLabels({tr("Control"), tr("Function")});
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    for (int r = 0; r < rows.size(); ++r) {
        table->setItem(r, 0, new QTableWidgetItem(rows[r].first));
        table->setItem(r, 1, new QTableWidgetItem(rows[r].second));
    }
    table->resizeColumnsToContents();
    table->horizontalHeader()->setStretchLastSection(true);
    auto* note = new QLabel(
        tr("Velocity control: the sticks stream VEL at 25 Hz while deflected; centred, the vehicle "
           "holds (HOLD is sent once). Position control: the sticks are ignored. Unplugging the "
           "pad sends HOLD and raises a warning. Deadzone and expo: Settings → Gamepad."),
        this);
    note->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(picture, 1);
    layout->addWidget(table);
    layout->addWidget(note);
    layout->addWidget(buttons);
}

}  // namespace kestrel::station
