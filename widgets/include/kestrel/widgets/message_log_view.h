// MessageLogView: the message log as the operator sees it — the seed's quick-filter tabs (with a
// count of the rows each tab holds, message_log_tabs.h), level tick boxes, a source chooser, a
// search field, per-level counts, and the table (newest at the bottom, follows new rows while the
// view is at the bottom). Rows are selectable; Ctrl+C and the context menu copy them as
// tab-separated lines. showLevel() is what a click on a warning light does: it selects the level's
// tab, clears the source and text filters and selects (highlights) that level's rows.
// The filter choice round-trips through saveState()/restoreState() (the app keeps it in
// QSettings). It owns its MessageLogModel and MessageLogFilter. Retranslates itself on
// QEvent::LanguageChange. GUI thread only.
#pragma once

#include <QVariantMap>
#include <QWidget>

#include <vector>

#include "kestrel/widgets/message_log_filter.h"
#include "kestrel/widgets/message_log_model.h"
#include "kestrel/widgets/message_log_tabs.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTabBar;
class QTableView;

namespace kestrel::widgets {

class MessageLogView : public QWidget {
    Q_OBJECT
  public:
    // max_rows: the model's bound (oldest rows dropped beyond it).
    explicit MessageLogView(QWidget* parent = nullptr, int max_rows = 50000);

    void addMessage(MessageLevel level, const QString& source, const QString& text,
                    const QDateTime& time = QDateTime::currentDateTime());

    MessageLogModel* model() const { return model_; }
    MessageLogFilter* filter() const { return filter_; }
    QTableView* table() const { return table_; }
    QTabBar* tabBar() const { return tabs_; }
    QString countsText() const;    // what the counts label shows
    QString selectedText() const;  // selected rows, tab-separated, one per line
    void copySelection() const;    // selectedText() to the clipboard

    void setCurrentTab(int index);  // index into messageTabs()
    int currentTab() const;
    int tabCount(int index) const;  // rows held that the tab accepts (other filters ignored)
    void setSourceFilter(const QString& source);  // "" = all sources
    void setSearchText(const QString& text);
    void setLevelShown(MessageLevel level, bool shown);

    // Selects the level's tab, shows every row of that level and selects them; returns how many.
    int showLevel(MessageLevel level);

    // Keys: tab (tab id), source, search, levels (bit mask). Unknown keys are ignored; a missing
    // or invalid value keeps the current choice.
    QVariantMap saveState() const;
    void restoreState(const QVariantMap& state);

  signals:
    void filtersChanged();  // the operator changed a tab, a level box, the source or the search

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslateUi();
    void updateCounts();
    void updateSources();
    void updateTabTexts();
    void countRows(int first, int last, int sign);
    void recountAll();

    MessageLogModel* model_;
    MessageLogFilter* filter_;
    QTabBar* tabs_ = nullptr;
    std::vector<int> tab_counts_;
    QCheckBox* level_boxes_[kMessageLevelCount] = {};
    QComboBox* source_box_ = nullptr;
    QLineEdit* search_ = nullptr;
    QLabel* counts_ = nullptr;
    QTableView* table_ = nullptr;
    QAction* copy_ = nullptr;
};

}  // namespace kestrel::widgets
