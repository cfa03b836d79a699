// DeviceTableModel: the vehicle's sensor devices as a table, one row per device, from plain values
// (DeviceInfo); no network, no protocol. The app's feed decodes the daemon's reports into these
// structs; the model only decides what a row looks like.
//
// Columns (Column): sensor, state, driver, endpoint, model, firmware, serial, link, rate (Hz),
// samples, errors, last sample, last error. Empty text = not reported; a number left unset shows
// an empty cell.
//
// Colours (ForegroundRole, and a swatch in DecorationRole for the link and state cells):
// - link: ok green, stalled amber, reconnecting red, connecting grey (anything else: no colour);
// - state: ok green, degraded amber, failed red, off grey.
// - errors: amber text when above 0; while rising (the count went up at an update within the
//   last kErrorHighlightMs) red bold text on a light red background. A device's first report is
//   never "rising": there is nothing to compare it with.
// - Not Live (Freshness): every cell is grey and nothing is highlighted — the values are old.
//
// Rows keep the order given to setDevices(); the same devices in the same order update in place
// (dataChanged, so a selection survives the once-a-second refresh), anything else resets.
// Time is injected (now_ms of setDevices: any monotonic ms clock), so tests need no waiting.
// Retranslates its headers with retranslate() (DevicesView calls it on LanguageChange).
// GUI thread only.
#pragma once

#include <QAbstractTableModel>
#include <QColor>
#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace kestrel::widgets {

// One sensor device as the vehicle reports it. Texts are display text (no wire escaping).
struct DeviceInfo {
    QString component;  // lidar | imu | sonar | … (the row's key)
    QString state;      // ok | degraded | failed | off
    QString link;       // connecting | ok | stalled | reconnecting
    QString driver;     // scip2 | xbus | srf02 | …
    QString endpoint;   // /dev/ttyACM0, tcp:192.168.0.10:10940
    QString model, firmware, serial;
    std::optional<double> rate_hz;  // samples/s over the last second
    std::optional<qint64> samples;  // since the driver started
    std::optional<qint64> errors;
    QString last;        // the last sample as text
    QString last_error;  // the last error as text

    bool operator==(const DeviceInfo&) const = default;
};

// The vehicle's actuator (the flight-controller link), shown under the table.
struct ActuatorInfo {
    QString state;   // ok | degraded | …
    QString name;    // e.g. mavlink, sim
    QString detail;  // why commands do not reach the vehicle, when not ok

    bool operator==(const ActuatorInfo&) const = default;
};

// How current the table is; everything but Live greys the rows.
enum class DeviceFreshness {
    Disconnected,  // no link: what is shown is from the last connection (or nothing)
    Waiting,       // connected, no report yet in this session
    Live,          // a report within the staleness limit
    Stale,         // connected, but no report for longer than the limit
};

inline constexpr QRgb kDeviceOkColour = 0xff2e7d32;     // green
inline constexpr QRgb kDeviceAmberColour = 0xffb26a00;  // amber, readable on white
inline constexpr QRgb kDeviceRedColour = 0xffc62828;    // red
inline constexpr QRgb kDeviceGreyColour = 0xff808080;   // connecting, off, and stale rows
inline constexpr QRgb kDeviceErrorBackground = 0xffffcdd2;
inline constexpr qint64 kErrorHighlightMs = 10000;  // a rise stays highlighted this long

class DeviceTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column {
        Sensor,
        State,
        Driver,
        Endpoint,
        Model,
        Firmware,
        Serial,
        Link,
        Rate,
        Samples,
        Errors,
        Last,
        LastError,
        ColumnCount
    };
    Q_ENUM(Column)

    explicit DeviceTableModel(QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    // Replaces the rows; `now_ms` dates the update (for "errors rising").
    void setDevices(std::vector<DeviceInfo> devices, qint64 now_ms);
    const std::vector<DeviceInfo>& devices() const { return devices_; }
    const DeviceInfo& device(int row) const { return devices_.at(static_cast<std::size_t>(row)); }
    // True while row's error count rose within kErrorHighlightMs of the last update.
    bool errorsRising(int row) const;

    void setActuator(std::optional<ActuatorInfo> actuator);
    const std::optional<ActuatorInfo>& actuator() const { return actuator_; }

    // `age_ms`: how long since the last report (Stale), or since connecting (Waiting).
    void setFreshness(DeviceFreshness freshness, qint64 age_ms = 0);
    DeviceFreshness freshness() const { return freshness_; }
    qint64 ageMs() const { return age_ms_; }

    // A remark from the feed shown above the table (e.g. the vehicle refused the report); already
    // translated by the caller. Empty: none.
    void setNote(const QString& note);
    QString note() const { return note_; }

    void retranslate();

    // The colour of a link / state word, invalid for none (what the cells use while Live).
    static QColor linkColour(const QString& link);
    static QColor stateColour(const QString& state);

  signals:
    // The actuator, the freshness or the note changed (the rows have the model's own signals).
    void summaryChanged();

  private:
    QVariant display(const DeviceInfo& d, int column) const;

    std::vector<DeviceInfo> devices_;
    std::optional<ActuatorInfo> actuator_;
    DeviceFreshness freshness_ = DeviceFreshness::Disconnected;
    qint64 age_ms_ = 0;
    QString note_;
    qint64 now_ms_ = 0;
    // Per component: the error count seen last, and when it last went up.
    std::map<QString, qint64> last_errors_;
    std::map<QString, qint64> rise_ms_;
};

}  // namespace kestrel::widgets
