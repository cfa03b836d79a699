// MessageLogFilter: a proxy over MessageLogModel selecting rows by quick-filter tab
// (message_log_tabs.h), by level (a set, or "at least"), by source (exact, case-insensitive;
// empty = all) and by free text (case-insensitive substring of the text or the source). A row is
// shown when it passes all four. GUI thread only.
#pragma once

#include <QSortFilterProxyModel>

#include "kestrel/widgets/message_log_model.h"
#include "kestrel/widgets/message_log_tabs.h"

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
    void setTab(int index);  // an index into messageTabs(); out of range = General
    int tab() const { return tab_; }

  signals:
    void filterChanged();

  protected:
    bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

  private:
    void changed();

    unsigned levels_ = 0xF;  // bit i = MessageLevel i shown
    QString source_;
    QString text_;
    int tab_ = 0;
};

}  // namespace kestrel::widgets
