// ColourLegend: refuses a bad range or too few stops, interpolates its stops as drawn, and the
// bar it paints shows the ramp's ends where they belong (left = low, right = high).
#include <QImage>
#include <QTest>

#include "kestrel/widgets/colour_legend.h"

using kestrel::widgets::ColourLegend;

class TestColourLegend : public QObject {
    Q_OBJECT
  private slots:
    void refusesBadInput() {
        ColourLegend l;
        QVERIFY(l.setRange(0, 10, QStringLiteral("m")));
        QVERIFY(!l.setRange(5, 5, QStringLiteral("m")));
        QVERIFY(!l.setRange(NAN, 5, QStringLiteral("m")));
        QCOMPARE(l.low(), 0.0);
        QCOMPARE(l.high(), 10.0);
        QVERIFY(!l.setStops({qRgb(1, 2, 3)}));
        QVERIFY(l.setStops({qRgb(0, 0, 0), qRgb(200, 100, 0), qRgb(200, 200, 200)}));
        QCOMPARE(l.colourAt(0), qRgb(0, 0, 0));
        QCOMPARE(l.colourAt(0.25), qRgb(100, 50, 0));
        QCOMPARE(l.colourAt(0.75), qRgb(200, 150, 100));
        QCOMPARE(l.colourAt(2), qRgb(200, 200, 200));
    }

    void paintsTheRampLowToHigh() {
        ColourLegend l;
        l.setStops({qRgb(255, 0, 0), qRgb(0, 0, 255)});
        QVERIFY(l.setRange(0, 4, QStringLiteral("µSv/h"), 2));
        l.setTitle(QStringLiteral("Dose rate"));
        l.setNoValue(Qt::gray, QStringLiteral("none"));
        l.resize(l.sizeHint());
        const QImage img = l.grab().toImage();
        const QRect bar = l.barRect();
        QVERIFY(img.rect().contains(bar));
        const QRgb left = img.pixel(bar.left() + 1, bar.center().y());
        const QRgb right = img.pixel(bar.right() - 1, bar.center().y());
        QVERIFY2(qRed(left) > 240 && qBlue(left) < 15, qPrintable(QString::number(left, 16)));
        QVERIFY2(qBlue(right) > 240 && qRed(right) < 15, qPrintable(QString::number(right, 16)));
        const QRgb mid = img.pixel(bar.center());
        QVERIFY(std::abs(qRed(mid) - 128) < 8 && std::abs(qBlue(mid) - 128) < 8);
    }

    void categoricalEntriesDrawTheirSwatchesInOrder() {
        ColourLegend l;
        l.setTitle(QStringLiteral("Changes"));
        const QColor colours[] = {QColor(200, 20, 20), QColor(20, 200, 20), QColor(20, 20, 200)};
        l.setEntries({{colours[0], QStringLiteral("appeared")},
                      {colours[1], QStringLiteral("disappeared")},
                      {colours[2], QStringLiteral("unchanged")}});
        QVERIFY(l.categorical());
        QCOMPARE(l.entries().size(), std::size_t(3));
        QCOMPARE(l.entries()[1].text, QStringLiteral("disappeared"));
        QVERIFY(l.entrySwatchRect(3).isEmpty());
        l.resize(l.sizeHint());
        const QImage img = l.grab().toImage();
        int last_x = -1;
        for (int i = 0; i < 3; ++i) {
            const QRect sw = l.entrySwatchRect(i);
            QVERIFY(img.rect().contains(sw));
            QVERIFY(sw.left() > last_x);  // left to right, no overlap
            last_x = sw.right();
            QCOMPARE(QColor(img.pixel(sw.center())), colours[i]);
        }
        l.setEntries({});  // the ramp again
        QVERIFY(!l.categorical());
    }
};

QTEST_MAIN(TestColourLegend)
#include "tst_colour_legend.moc"
