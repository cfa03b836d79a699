#include "kestrel/widgets/device_table_model.h"

#include <QFont>

namespace kestrel::widgets {

namespace {

bool isNumeric(int column) {
    return column == DeviceTableModel::Rate || column == DeviceTableModel::Samples ||
           column == DeviceTableModel::Errors;
}

}  // namespace

DeviceTableModel::DeviceTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int DeviceTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(devices_.size());
}

int DeviceTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QColor DeviceTableModel::linkColour(const QString& link) {
    if (link == QLatin1String("ok")) return QColor::fromRgba(kDeviceOkColour);
    if (link == QLatin1String("stalled")) return QColor::fromRgba(kDeviceAmberColour);
    if (link == QLatin1String("reconnecting")) return QColor::fromRgba(kDeviceRedColour);
    if (link == QLatin1String("connecting")) return QColor::fromRgba(kDeviceGreyColour);
    return {};
}

QColor DeviceTableModel::stateColour(const QString& state) {
    if (state == QLatin1String("ok")) return QColor::fromRgba(kDeviceOkColour);
    if (state == QLatin1String("degraded")) return QColor::fromRgba(kDeviceAmberColour);
    if (state == QLatin1String("failed")) return QColor::fromRgba(kDeviceRedColour);
    if (state == QLatin1String("off")) return QColor::fromRgba(kDeviceGreyColour);
    return {};
}

QVariant DeviceTableModel::display(const DeviceInfo& d, int column) const {
    switch (column) {
        case Sensor:
            return d.component;
        case State:
            return d.state;
        case Driver:
            return d.driver;
        case Endpoint:
            return d.endpoint;
        case Model:
            return d.model;
        case Firmware:
            return d.firmware;
        case Serial:
            return d.serial;
        case Link:
            return d.link;
        case Rate:
            return d.rate_hz ? QString::number(*d.rate_hz, 'f', 1) : QString();
        case Samples:
            return d.samples ? QString::number(*d.samples) : QString();
        case Errors:
            return d.errors ? QString::number(*d.errors) : QString();
        case Last:
            return d.last;
        case LastError:
            return d.last_error;
        default:
            return {};
    }
}

bool DeviceTableModel::errorsRising(int row) const {
    if (row < 0 || row >= rowCount()) return false;
    const auto it = rise_ms_.find(device(row).component);
    return it != rise_ms_.end() && now_ms_ - it->second < kErrorHighlightMs;
}

QVariant DeviceTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) return {};
    const DeviceInfo& d = device(index.row());
    const int column = index.column();
    // Old values are shown, but never in colours that claim the device is fine (or failing) now.
    const bool live = freshness_ == DeviceFreshness::Live;
    switch (role) {
        case Qt::DisplayRole:
            return display(d, column);
        case Qt::ToolTipRole:
            // Endpoints and sample texts are often wider than their column.
            if (column == Endpoint || column == Last || column == LastError) {
                const QString text = display(d, column).toString();
                return text.isEmpty() ? QVariant() : QVariant(text);
            }
            return {};
        case Qt::TextAlignmentRole:
            if (isNumeric(column))
                return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
            return {};
        case Qt::ForegroundRole: {
            if (!live) return QColor::fromRgba(kDeviceGreyColour);
            QColor c;
            if (column == Link) c = linkColour(d.link);
            if (column == State) c = stateColour(d.state);
            if (column == Errors && d.errors && *d.errors > 0)
                c = QColor::fromRgba(errorsRising(index.row()) ? kDeviceRedColour
                                                               : kDeviceAmberColour);
            return c.isValid() ? QVariant(c) : QVariant();
        }
        case Qt::DecorationRole: {
            QColor c;
            if (column == Link) c = linkColour(d.link);
            if (column == State) c = stateColour(d.state);
            if (!c.isValid()) return {};
            return live ? c : QColor::fromRgba(kDeviceGreyColour);
        }
        case Qt::BackgroundRole:
            if (live && column == Errors && errorsRising(index.row()))
                return QColor::fromRgba(kDeviceErrorBackground);
            return {};
        case Qt::FontRole:
            if (live && column == Errors && errorsRising(index.row())) {
                QFont bold;
                bold.setBold(true);
                return bold;
            }
            return {};
        default:
            return {};
    }
}

QVariant DeviceTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Sensor:
            return tr("Sensor");
        case State:
            return tr("State");
        case Driver:
            return tr("Driver");
        case Endpoint:
            return tr("Endpoint");
        case Model:
            return tr("Model");
        case Firmware:
            return tr("Firmware");
        case Serial:
            return tr("Serial");
        case Link:
            return tr("Link");
        case Rate:
            return tr("Rate (Hz)");
        case Samples:
            return tr("Samples");
        case Errors:
            return tr("Errors");
        case Last:
            return tr("Last sample");
        case LastError:
            return tr("Last error");
        default:
            return {};
    }
}

void DeviceTableModel::setDevices(std::vector<DeviceInfo> devices, qint64 now_ms) {
    now_ms_ = now_ms;
    for (const DeviceInfo& d : devices) {
        if (!d.errors) continue;
        const auto seen = last_errors_.find(d.component);
        // A count that went down is a restarted driver, not a rise.
        if (seen != last_errors_.end() && *d.errors > seen->second) rise_ms_[d.component] = now_ms;
        last_errors_[d.component] = *d.errors;
    }
    bool same_rows = devices.size() == devices_.size();
    for (std::size_t i = 0; same_rows && i < devices.size(); ++i)
        same_rows = devices[i].component == devices_[i].component;
    if (same_rows) {
        devices_ = std::move(devices);
        // Also unchanged rows: a highlight may have expired with the new now_ms.
        if (!devices_.empty())
            emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    devices_ = std::move(devices);
    endResetModel();
}

void DeviceTableModel::setActuator(std::optional<ActuatorInfo> actuator) {
    if (actuator == actuator_) return;
    actuator_ = std::move(actuator);
    emit summaryChanged();
}

void DeviceTableModel::setFreshness(DeviceFreshness freshness, qint64 age_ms) {
    if (freshness == freshness_ && age_ms == age_ms_) return;
    const bool live_changed =
        (freshness == DeviceFreshness::Live) != (freshness_ == DeviceFreshness::Live);
    freshness_ = freshness;
    age_ms_ = age_ms;
    // Every cell's colours depend on whether the data is live.
    if (live_changed && !devices_.empty())
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    emit summaryChanged();
}

void DeviceTableModel::setNote(const QString& note) {
    if (note == note_) return;
    note_ = note;
    emit summaryChanged();
}

void DeviceTableModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
}

}  // namespace kestrel::widgets
