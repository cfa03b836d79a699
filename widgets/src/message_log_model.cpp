#include "kestrel/widgets/message_log_model.h"

#include <QBrush>
#include <QColor>

#include <algorithm>

namespace kestrel::widgets {

QString levelName(MessageLevel level) {
    switch (level) {
        case MessageLevel::Info:
            return QStringLiteral("info");
        case MessageLevel::Warning:
            return QStringLiteral("warning");
        case MessageLevel::Error:
            return QStringLiteral("error");
        case MessageLevel::Fatal:
            return QStringLiteral("fatal");
    }
    return {};
}

std::optional<MessageLevel> levelFromName(const QString& name) {
    for (int i = 0; i < kMessageLevelCount; ++i) {
        const auto level = static_cast<MessageLevel>(i);
        if (name.compare(levelName(level), Qt::CaseInsensitive) == 0) return level;
    }
    return std::nullopt;
}

MessageLogModel::MessageLogModel(QObject* parent, int max_rows)
    : QAbstractTableModel(parent), max_rows_(std::max(1, max_rows)) {}

void MessageLogModel::append(const LogEntry& entry) {
    if (static_cast<int>(rows_.size()) >= max_rows_) {
        beginRemoveRows({}, 0, 0);
        --counts_[static_cast<std::size_t>(rows_.front().level)];
        rows_.pop_front();
        endRemoveRows();
    }
    const int row = static_cast<int>(rows_.size());
    beginInsertRows({}, row, row);
    rows_.push_back(entry);
    ++counts_[static_cast<std::size_t>(entry.level)];
    endInsertRows();
    emit countsChanged();
    if (!sources_.contains(entry.source)) {
        // Sources are kept even after their rows age out: a filter choice must not vanish.
        sources_.append(entry.source);
        sources_.sort(Qt::CaseInsensitive);
        emit sourcesChanged();
    }
}

void MessageLogModel::clear() {
    beginResetModel();
    rows_.clear();
    counts_.fill(0);
    endResetModel();
    emit countsChanged();
}

int MessageLogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int MessageLogModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant MessageLogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const LogEntry& e = entry(index.row());
    switch (role) {
        case Qt::DisplayRole:
        case Qt::ToolTipRole:
            switch (index.column()) {
                case TimeColumn:
                    return e.time.toString(QStringLiteral("hh:mm:ss.zzz"));
                case LevelColumn:
                    return levelName(e.level);
                case SourceColumn:
                    return e.source;
                case TextColumn:
                    return e.text;
                default:
                    return {};
            }
        case Qt::ForegroundRole:
            switch (e.level) {
                case MessageLevel::Info:
                    return {};
                case MessageLevel::Warning:
                    return QBrush(QColor(170, 110, 0));
                case MessageLevel::Error:
                    return QBrush(QColor(200, 0, 0));
                case MessageLevel::Fatal:
                    return QBrush(QColor(255, 255, 255));
            }
            return {};
        case Qt::BackgroundRole:
            if (e.level == MessageLevel::Fatal) return QBrush(QColor(160, 0, 0));
            return {};
        case LevelRole:
            return static_cast<int>(e.level);
        case SourceRole:
            return e.source;
        default:
            return {};
    }
}

QVariant MessageLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case TimeColumn:
            return tr("Time");
        case LevelColumn:
            return tr("Level");
        case SourceColumn:
            return tr("Source");
        case TextColumn:
            return tr("Message");
        default:
            return {};
    }
}

}  // namespace kestrel::widgets
