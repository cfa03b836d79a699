// MessageLogView: the message log as the operator sees it — level tick boxes, a source chooser,
// a search field, per-level counts, and the table (newest at the bottom, follows new rows while
// the view is at the bottom). Rows are selectable; Ctrl+C and the context menu copy them as
// tab-separated lines. It owns its MessageLogModel and MessageLogFilter. GUI thread only.
#pragma once

#include <QWidget>

#include "kestrel/widgets/message_log_filter.h"
#include "kestrel/widgets/message_log_model.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableView;

namespace kestrel::widgets {

class MessageLogView : public QWidget {
    Q_OBJECT
  public:
    explicit MessageLogView(QWidget* parent = nullptr);

    void addMessage(MessageLevel level, const QString& source, const QString& text,
                    const QDateTime& time = QDateTime::currentDateTime());

    MessageLogModel* model() const { return model_; }
    MessageLogFilter* filter() const { return filter_; }
    QTableView* table() const { return table_; }
    QString countsText() const;    // what the counts label shows
    QString selectedText() const;  // selected rows, tab-separated, one per line
    void copySelection() const;    // selectedText() to the clipboard

  private:
    void updateCounts();
    void updateSources();

    MessageLogModel* model_;
    MessageLogFilter* filter_;
    QCheckBox* level_boxes_[kMessageLevelCount] = {};
    QComboBox* source_box_ = nullptr;
    QLineEdit* search_ = nullptr;
    QLabel* counts_ = nullptr;
    QTableView* table_ = nullptr;
};

}  // namespace kestrel::widgets
