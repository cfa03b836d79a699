#include "kestrel/widgets/message_log_view.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelection>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QTabBar>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace kestrel::widgets {

MessageLogView::MessageLogView(QWidget* parent, int max_rows)
    : QWidget(parent),
      model_(new MessageLogModel(this, max_rows)),
      filter_(new MessageLogFilter(this)) {
    filter_->setSourceModel(model_);

    tabs_ = new QTabBar(this);
    tabs_->setExpanding(false);
    tabs_->setDrawBase(false);
    tab_counts_.assign(messageTabs().size(), 0);
    for (std::size_t i = 0; i < messageTabs().size(); ++i)
        tabs_->addTab(QString());
    connect(tabs_, &QTabBar::currentChanged, this, [this](int index) {
        filter_->setTab(index);
        emit filtersChanged();
    });

    auto* bar = new QHBoxLayout;
    for (int i = 0; i < kMessageLevelCount; ++i) {
        auto* box = new QCheckBox(this);
        box->setChecked(true);
        const auto level = static_cast<MessageLevel>(i);
        connect(box, &QCheckBox::toggled, this, [this, level](bool on) {
            filter_->setLevelEnabled(level, on);
            emit filtersChanged();
        });
        level_boxes_[i] = box;
        bar->addWidget(box);
    }
    source_box_ = new QComboBox(this);
    source_box_->addItem(QString(), QString());
    connect(source_box_, &QComboBox::currentIndexChanged, this, [this](int) {
        filter_->setSource(source_box_->currentData().toString());
        emit filtersChanged();
    });
    bar->addWidget(source_box_);
    search_ = new QLineEdit(this);
    search_->setClearButtonEnabled(true);
    connect(search_, &QLineEdit::textChanged, this, [this](const QString& text) {
        filter_->setText(text);
        emit filtersChanged();
    });
    bar->addWidget(search_, 1);

    counts_ = new QLabel(this);

    table_ = new QTableView(this);
    table_->setModel(filter_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setWordWrap(false);
    table_->setContextMenuPolicy(Qt::ActionsContextMenu);
    copy_ = new QAction(table_);
    copy_->setShortcut(QKeySequence::Copy);
    copy_->setShortcutContext(Qt::WidgetShortcut);
    connect(copy_, &QAction::triggered, this, &MessageLogView::copySelection);
    table_->addAction(copy_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);
    layout->addLayout(bar);
    layout->addWidget(counts_);
    layout->addWidget(table_, 1);

    connect(model_, &MessageLogModel::countsChanged, this, &MessageLogView::updateCounts);
    connect(filter_, &MessageLogFilter::filterChanged, this, &MessageLogView::updateCounts);
    connect(model_, &MessageLogModel::sourcesChanged, this, &MessageLogView::updateSources);
    // Tab counts follow the model row by row: a row is counted when it arrives and uncounted
    // just before the bounded model drops it, so no full recount happens at 50 000 rows.
    connect(model_, &QAbstractItemModel::rowsInserted, this,
            [this](const QModelIndex&, int first, int last) { countRows(first, last, +1); });
    connect(model_, &QAbstractItemModel::rowsAboutToBeRemoved, this,
            [this](const QModelIndex&, int first, int last) { countRows(first, last, -1); });
    connect(model_, &QAbstractItemModel::modelReset, this, &MessageLogView::recountAll);
    // Follow new rows only while the operator is looking at the newest ones.
    connect(filter_, &QAbstractItemModel::rowsAboutToBeInserted, this, [this] {
        QScrollBar* bar = table_->verticalScrollBar();
        const bool at_bottom = bar->value() >= bar->maximum();
        if (at_bottom)
            QMetaObject::invokeMethod(table_, &QTableView::scrollToBottom, Qt::QueuedConnection);
    });
    retranslateUi();
}

void MessageLogView::retranslateUi() {
    const QString level_labels[kMessageLevelCount] = {tr("Info"), tr("Warning"), tr("Error"),
                                                      tr("Fatal")};
    for (int i = 0; i < kMessageLevelCount; ++i)
        level_boxes_[i]->setText(level_labels[i]);
    source_box_->setItemText(0, tr("All sources"));
    source_box_->setToolTip(tr("Show only this source"));
    search_->setPlaceholderText(tr("Search"));
    copy_->setText(tr("Copy"));
    emit model_->headerDataChanged(Qt::Horizontal, 0, MessageLogModel::ColumnCount - 1);
    updateTabTexts();
    updateCounts();
}

void MessageLogView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

void MessageLogView::addMessage(MessageLevel level, const QString& source, const QString& text,
                                const QDateTime& time) {
    model_->append(LogEntry{time, level, source, text});
}

void MessageLogView::countRows(int first, int last, int sign) {
    const auto& tabs = messageTabs();
    for (int row = first; row <= last; ++row) {
        const LogEntry& e = model_->entry(row);
        for (std::size_t t = 0; t < tabs.size(); ++t) {
            if (tabAccepts(tabs[t], e.level, e.source)) tab_counts_[t] += sign;
        }
    }
    updateTabTexts();
}

void MessageLogView::recountAll() {
    std::fill(tab_counts_.begin(), tab_counts_.end(), 0);
    if (model_->rowCount() > 0) {
        countRows(0, model_->rowCount() - 1, +1);
    } else {
        updateTabTexts();
    }
}

void MessageLogView::updateTabTexts() {
    const auto& tabs = messageTabs();
    for (std::size_t t = 0; t < tabs.size(); ++t) {
        //: A message-log tab: its name and how many messages it holds.
        tabs_->setTabText(static_cast<int>(t),
                          tr("%1 (%2)").arg(tr(tabs[t].title)).arg(tab_counts_[t]));
    }
}

int MessageLogView::tabCount(int index) const {
    if (index < 0 || index >= static_cast<int>(tab_counts_.size())) return 0;
    return tab_counts_[static_cast<std::size_t>(index)];
}

void MessageLogView::setCurrentTab(int index) {
    if (index < 0 || index >= tabs_->count()) index = 0;
    tabs_->setCurrentIndex(index);
    filter_->setTab(index);
}

int MessageLogView::currentTab() const {
    return tabs_->currentIndex();
}

void MessageLogView::setSourceFilter(const QString& source) {
    int index = source_box_->findData(source);
    if (index < 0 && !source.isEmpty()) {
        // A remembered source that has not spoken yet in this session: offer it anyway.
        source_box_->addItem(source, source);
        index = source_box_->count() - 1;
    }
    source_box_->setCurrentIndex(std::max(0, index));
}

void MessageLogView::setSearchText(const QString& text) {
    search_->setText(text);
}

void MessageLogView::setLevelShown(MessageLevel level, bool shown) {
    level_boxes_[static_cast<int>(level)]->setChecked(shown);
}

int MessageLogView::showLevel(MessageLevel level) {
    setCurrentTab(messageTabForLevel(level));
    setLevelShown(level, true);
    setSourceFilter(QString());
    setSearchText(QString());
    QItemSelection selection;
    int count = 0;
    QModelIndex last;
    for (int row = 0; row < filter_->rowCount(); ++row) {
        const QModelIndex index = filter_->index(row, 0);
        if (index.data(MessageLogModel::LevelRole).toInt() != static_cast<int>(level)) continue;
        selection.select(index, filter_->index(row, MessageLogModel::ColumnCount - 1));
        last = index;
        ++count;
    }
    table_->selectionModel()->select(
        selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    if (last.isValid()) table_->scrollTo(last);
    return count;
}

QVariantMap MessageLogView::saveState() const {
    unsigned levels = 0;
    for (int i = 0; i < kMessageLevelCount; ++i) {
        if (level_boxes_[i]->isChecked()) levels |= 1u << i;
    }
    const int tab = std::max(0, currentTab());
    return {{QStringLiteral("tab"), messageTabs()[static_cast<std::size_t>(tab)].id},
            {QStringLiteral("source"), filter_->source()},
            {QStringLiteral("search"), search_->text()},
            {QStringLiteral("levels"), levels}};
}

void MessageLogView::restoreState(const QVariantMap& state) {
    const int tab = messageTabIndex(state.value(QStringLiteral("tab")).toString());
    if (tab >= 0) setCurrentTab(tab);
    const QVariant source = state.value(QStringLiteral("source"));
    if (source.isValid()) setSourceFilter(source.toString());
    const QVariant search = state.value(QStringLiteral("search"));
    if (search.isValid()) setSearchText(search.toString());
    bool ok = false;
    const unsigned levels = state.value(QStringLiteral("levels")).toUInt(&ok);
    if (ok && levels <= kAllLevels) {
        for (int i = 0; i < kMessageLevelCount; ++i)
            level_boxes_[i]->setChecked((levels >> i) & 1u);
    }
}

QString MessageLogView::countsText() const {
    return tr("Info %1 · Warning %2 · Error %3 · Fatal %4 — showing %5 of %6")
        .arg(model_->count(MessageLevel::Info))
        .arg(model_->count(MessageLevel::Warning))
        .arg(model_->count(MessageLevel::Error))
        .arg(model_->count(MessageLevel::Fatal))
        .arg(filter_->rowCount())
        .arg(model_->rowCount());
}

void MessageLogView::updateCounts() {
    counts_->setText(countsText());
}

void MessageLogView::updateSources() {
    const QString current = source_box_->currentData().toString();
    QSignalBlocker block(source_box_);
    while (source_box_->count() > 1)
        source_box_->removeItem(1);
    for (const QString& s : model_->sources())
        source_box_->addItem(s, s);
    int index = source_box_->findData(current);
    if (index < 0 && !current.isEmpty()) {
        source_box_->addItem(current, current);
        index = source_box_->count() - 1;
    }
    source_box_->setCurrentIndex(std::max(0, index));
}

QString MessageLogView::selectedText() const {
    QModelIndexList rows = table_->selectionModel()->selectedRows();
    std::sort(rows.begin(), rows.end(),
              [](const QModelIndex& a, const QModelIndex& b) { return a.row() < b.row(); });
    QStringList lines;
    for (const QModelIndex& row : rows) {
        QStringList fields;
        for (int c = 0; c < MessageLogModel::ColumnCount; ++c) {
            fields << filter_->index(row.row(), c).data().toString();
        }
        lines << fields.join(QLatin1Char('\t'));
    }
    return lines.join(QLatin1Char('\n'));
}

void MessageLogView::copySelection() const {
    const QString text = selectedText();
    if (!text.isEmpty()) QApplication::clipboard()->setText(text);
}

}  // namespace kestrel::widgets
