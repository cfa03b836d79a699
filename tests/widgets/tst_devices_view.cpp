// DeviceTableModel and DevicesView from plain values: rows and cells, link/state colours, the
// error-rise highlight and its expiry, greyed stale rows, the empty-vehicle hint, the actuator
// line, and in-place updates. Offscreen, no network.
#include <QFont>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>

#include "kestrel/widgets/device_table_model.h"
#include "kestrel/widgets/devices_view.h"

using namespace kestrel::widgets;

namespace {

DeviceInfo imu(qint64 errors = 0, const QString& link = QStringLiteral("ok")) {
    DeviceInfo d;
    d.component = QStringLiteral("imu");
    d.state = QStringLiteral("ok");
    d.link = link;
    d.driver = QStringLiteral("xbus");
    d.endpoint = QStringLiteral("/dev/ttyUSB0");
    d.model = QStringLiteral("MTi-G-710");
    d.firmware = QStringLiteral("1.8.2");
    d.serial = QStringLiteral("037003F2");
    d.rate_hz = 100.0;
    d.samples = 5120;
    d.errors = errors;
    d.last = QStringLiteral("roll 1.2 pitch -0.4 yaw 90.1 deg, az 9.81 m/s2");
    return d;
}

DeviceInfo sonar() {
    DeviceInfo d;  // only what a minimal report carries
    d.component = QStringLiteral("sonar");
    d.state = QStringLiteral("degraded");
    d.link = QStringLiteral("stalled");
    d.driver = QStringLiteral("srf02");
    return d;
}

QColor foreground(const DeviceTableModel& m, int row, int column) {
    return m.data(m.index(row, column), Qt::ForegroundRole).value<QColor>();
}

QString cell(const DeviceTableModel& m, int row, int column) {
    return m.data(m.index(row, column)).toString();
}

}  // namespace

class TestDevicesView : public QObject {
    Q_OBJECT
  private slots:
    void rowsFromPlainValues() {
        DeviceTableModel m;
        m.setFreshness(DeviceFreshness::Live);
        m.setDevices({imu(), sonar()}, 0);
        QCOMPARE(m.rowCount(), 2);
        QCOMPARE(m.columnCount(), int(DeviceTableModel::ColumnCount));
        QCOMPARE(cell(m, 0, DeviceTableModel::Sensor), QStringLiteral("imu"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Driver), QStringLiteral("xbus"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Endpoint), QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Model), QStringLiteral("MTi-G-710"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Firmware), QStringLiteral("1.8.2"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Serial), QStringLiteral("037003F2"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Rate), QStringLiteral("100.0"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Samples), QStringLiteral("5120"));
        QCOMPARE(cell(m, 0, DeviceTableModel::Errors), QStringLiteral("0"));
        QVERIFY(cell(m, 0, DeviceTableModel::Last).startsWith(QStringLiteral("roll 1.2")));
        // Not reported: empty cells, not "0".
        QCOMPARE(cell(m, 1, DeviceTableModel::Rate), QString());
        QCOMPARE(cell(m, 1, DeviceTableModel::Samples), QString());
        QCOMPARE(cell(m, 1, DeviceTableModel::Model), QString());
        QCOMPARE(m.headerData(DeviceTableModel::Link, Qt::Horizontal).toString(),
                 QStringLiteral("Link"));
        QCOMPARE(m.headerData(DeviceTableModel::Rate, Qt::Horizontal).toString(),
                 QStringLiteral("Rate (Hz)"));
        QCOMPARE(m.data(m.index(0, DeviceTableModel::Endpoint), Qt::ToolTipRole).toString(),
                 QStringLiteral("/dev/ttyUSB0"));
    }

    void linkAndStateColours() {
        DeviceTableModel m;
        m.setFreshness(DeviceFreshness::Live);
        m.setDevices({imu(0, QStringLiteral("ok")), sonar()}, 0);
        QCOMPARE(foreground(m, 0, DeviceTableModel::Link).rgba(), kDeviceOkColour);
        QCOMPARE(foreground(m, 1, DeviceTableModel::Link).rgba(), kDeviceAmberColour);
        QCOMPARE(foreground(m, 0, DeviceTableModel::State).rgba(), kDeviceOkColour);
        QCOMPARE(foreground(m, 1, DeviceTableModel::State).rgba(), kDeviceAmberColour);
        QCOMPARE(
            m.data(m.index(0, DeviceTableModel::Link), Qt::DecorationRole).value<QColor>().rgba(),
            kDeviceOkColour);
        // Plain cells keep the palette's colour.
        QVERIFY(!m.data(m.index(0, DeviceTableModel::Driver), Qt::ForegroundRole).isValid());
        m.setDevices({imu(0, QStringLiteral("reconnecting")), sonar()}, 1000);
        QCOMPARE(foreground(m, 0, DeviceTableModel::Link).rgba(), kDeviceRedColour);
        m.setDevices({imu(0, QStringLiteral("connecting")), sonar()}, 2000);
        QCOMPARE(foreground(m, 0, DeviceTableModel::Link).rgba(), kDeviceGreyColour);
        QVERIFY(!DeviceTableModel::linkColour(QStringLiteral("warp")).isValid());
        QCOMPARE(DeviceTableModel::stateColour(QStringLiteral("off")).rgba(), kDeviceGreyColour);
        QCOMPARE(DeviceTableModel::stateColour(QStringLiteral("failed")).rgba(), kDeviceRedColour);
    }

    void errorsHighlightedWhileRising() {
        DeviceTableModel m;
        m.setFreshness(DeviceFreshness::Live);
        const int row = 0;
        const QModelIndex errors = m.index(row, DeviceTableModel::Errors);
        m.setDevices({imu(3)}, 0);
        // The first report has nothing to rise from: amber (errors > 0), not highlighted.
        QVERIFY(!m.errorsRising(row));
        QCOMPARE(foreground(m, row, DeviceTableModel::Errors).rgba(), kDeviceAmberColour);
        QVERIFY(!m.data(errors, Qt::BackgroundRole).isValid());

        m.setDevices({imu(5)}, 1000);
        QVERIFY(m.errorsRising(row));
        QCOMPARE(m.data(m.index(row, DeviceTableModel::Errors), Qt::BackgroundRole)
                     .value<QColor>()
                     .rgba(),
                 kDeviceErrorBackground);
        QCOMPARE(foreground(m, row, DeviceTableModel::Errors).rgba(), kDeviceRedColour);
        QVERIFY(m.data(m.index(row, DeviceTableModel::Errors), Qt::FontRole).value<QFont>().bold());

        // Steady count: still highlighted until kErrorHighlightMs after the rise, then not.
        m.setDevices({imu(5)}, 1000 + kErrorHighlightMs - 1);
        QVERIFY(m.errorsRising(row));
        m.setDevices({imu(5)}, 1000 + kErrorHighlightMs);
        QVERIFY(!m.errorsRising(row));
        QVERIFY(!m.data(m.index(row, DeviceTableModel::Errors), Qt::BackgroundRole).isValid());

        // A restarted driver counts from 0 again: not a rise.
        m.setDevices({imu(0)}, 20000);
        QVERIFY(!m.errorsRising(row));
        m.setDevices({imu(1)}, 21000);
        QVERIFY(m.errorsRising(row));
    }

    void staleRowsAreGreyAndSaySo() {
        DevicesView view;
        DeviceTableModel& m = view.model();
        m.setFreshness(DeviceFreshness::Live);
        m.setDevices({imu(1)}, 0);
        m.setDevices({imu(2)}, 1000);
        QVERIFY(m.errorsRising(0));
        QVERIFY(view.statusText().contains(QStringLiteral("1 device")));
        QSignalSpy changed(&m, &QAbstractItemModel::dataChanged);
        m.setFreshness(DeviceFreshness::Stale, 4200);
        QCOMPARE(changed.size(), 1);  // every cell's colours changed
        for (int c = 0; c < DeviceTableModel::ColumnCount; ++c)
            QCOMPARE(foreground(m, 0, c).rgba(), kDeviceGreyColour);
        QVERIFY(!m.data(m.index(0, DeviceTableModel::Errors), Qt::BackgroundRole).isValid());
        QCOMPARE(
            m.data(m.index(0, DeviceTableModel::Link), Qt::DecorationRole).value<QColor>().rgba(),
            kDeviceGreyColour);
        QVERIFY2(view.statusText().contains(QStringLiteral("No report for 4 s")),
                 qPrintable(view.statusText()));

        m.setFreshness(DeviceFreshness::Disconnected);
        QVERIFY2(view.statusText().startsWith(QStringLiteral("Not connected: the values")),
                 qPrintable(view.statusText()));
        QCOMPARE(foreground(m, 0, DeviceTableModel::Link).rgba(), kDeviceGreyColour);
        m.setFreshness(DeviceFreshness::Live);
        QCOMPARE(foreground(m, 0, DeviceTableModel::Link).rgba(), kDeviceOkColour);

        m.setNote(QStringLiteral("the vehicle refused STATUS"));
        QVERIFY(view.statusText().endsWith(QStringLiteral("the vehicle refused STATUS")));
    }

    void emptyVehicleShowsAHint() {
        DevicesView view;
        DeviceTableModel& m = view.model();
        QVERIFY(!view.hintVisible());  // not connected: nothing to explain yet
        QCOMPARE(view.statusText(), QStringLiteral("Not connected"));
        m.setFreshness(DeviceFreshness::Waiting);
        QVERIFY(!view.hintVisible());
        m.setDevices({}, 0);
        m.setFreshness(DeviceFreshness::Live);
        QVERIFY(view.hintVisible());
        QVERIFY(view.hintText().contains(QStringLiteral("simulator")));
        m.setDevices({sonar()}, 1000);
        QVERIFY(!view.hintVisible());
        QCOMPARE(view.hintText(), QString());
    }

    void actuatorLine() {
        DevicesView view;
        DeviceTableModel& m = view.model();
        m.setFreshness(DeviceFreshness::Live);
        QCOMPARE(view.actuatorText(), QString());
        m.setActuator(ActuatorInfo{QStringLiteral("degraded"), QStringLiteral("mavlink"),
                                   QStringLiteral("no heartbeat for 2.0 s")});
        QCOMPARE(view.actuatorText(),
                 QStringLiteral("Actuator mavlink: degraded — no heartbeat for 2.0 s"));
        m.setActuator(ActuatorInfo{QStringLiteral("ok"), QStringLiteral("sim"), {}});
        QCOMPARE(view.actuatorText(), QStringLiteral("Actuator sim: ok"));
        m.setActuator(std::nullopt);
        QCOMPARE(view.actuatorText(), QString());
    }

    void sameDevicesUpdateInPlace() {
        DevicesView view;
        DeviceTableModel& m = view.model();
        m.setFreshness(DeviceFreshness::Live);
        m.setDevices({imu(), sonar()}, 0);
        view.table()->selectRow(1);
        QSignalSpy reset(&m, &QAbstractItemModel::modelReset);
        QSignalSpy changed(&m, &QAbstractItemModel::dataChanged);
        m.setDevices({imu(4), sonar()}, 1000);
        QCOMPARE(reset.size(), 0);
        QCOMPARE(changed.size(), 1);
        QCOMPARE(cell(m, 0, DeviceTableModel::Errors), QStringLiteral("4"));
        QVERIFY(view.table()->selectionModel()->isRowSelected(1, {}));
        m.setDevices({sonar()}, 2000);  // the IMU went away: the rows change
        QCOMPARE(reset.size(), 1);
        QCOMPARE(m.rowCount(), 1);
    }
};

QTEST_MAIN(TestDevicesView)
#include "tst_devices_view.moc"
