// MessageLogFilter: a proxy over MessageLogModel selecting rows by level (a set, or "at least"),
// by source (exact, case-insensitive; empty = all) and by free text (case-insensitive substring of
// the text or the source). GUI thread only.
#pragma once

#include <QSortFilterProxyModel>

#include "kestrel/widgets/message_log_model.h"

namespace kestrel::widgets {

class MessageLogFilter : public QSortFilterProxyModel {
    Q_OBJECT
  public:
    explicit MessageLogFilter(QObject* parent = nullptr);

    void setLevelEnabled(MessageLevel level, bool enabled);
    bool levelEnabled(MessageLevel level) const;
    void setMinimumLevel(MessageLevel level);  // enables exactly the levels >= level
    void setSource(const QString& source);
    QString source() const { return source_; }
    void setText(const QString& text);
    QString text() const { return text_; }

  signals:
    void filterChanged();

  protected:
    bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

  private:
    void changed();

    unsigned levels_ = 0xF;  // bit i = MessageLevel i shown
    QString source_;
    QString text_;
};

}  // namespace kestrel::widgets
