// MessageLogModel: the messenger's entries (time, level, source, text) as a table model, usable
// alone (the seed's tabs are MessageLogFilter proxies over it). Bounded: beyond max_rows the
// oldest rows are dropped, so memory stays flat. Counts per level cover the rows held.
// GUI thread only (it is a Qt model).
#pragma once

#include <QAbstractTableModel>
#include <QDateTime>
#include <QString>
#include <QStringList>

#include <array>
#include <deque>
#include <optional>

namespace kestrel::widgets {

// The messenger's levels, in increasing severity (mirrors RLLC's MSG levels; the app converts).
enum class MessageLevel { Info = 0, Warning = 1, Error = 2, Fatal = 3 };
inline constexpr int kMessageLevelCount = 4;
QString levelName(MessageLevel level);  // "info", "warning", "error", "fatal" (wire spelling)
std::optional<MessageLevel> levelFromName(const QString& name);  // case-insensitive

struct LogEntry {
    QDateTime time;
    MessageLevel level = MessageLevel::Info;
    QString source;
    QString text;
};

class MessageLogModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { TimeColumn = 0, LevelColumn, SourceColumn, TextColumn, ColumnCount };
    enum Role { LevelRole = Qt::UserRole + 1, SourceRole };  // int level, QString source

    explicit MessageLogModel(QObject* parent = nullptr, int max_rows = 50000);

    void append(const LogEntry& entry);
    void clear();

    const LogEntry& entry(int row) const { return rows_.at(static_cast<std::size_t>(row)); }
    int count(MessageLevel level) const { return counts_[static_cast<std::size_t>(level)]; }
    QStringList sources() const { return sources_; }  // distinct sources seen, sorted
    int maxRows() const { return max_rows_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

  signals:
    void countsChanged();
    void sourcesChanged();

  private:
    int max_rows_;
    std::deque<LogEntry> rows_;
    std::array<int, kMessageLevelCount> counts_{};
    QStringList sources_;
};

}  // namespace kestrel::widgets
