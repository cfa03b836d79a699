#include "kestrel/widgets/message_log_view.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace kestrel::widgets {

MessageLogView::MessageLogView(QWidget* parent)
    : QWidget(parent), model_(new MessageLogModel(this)), filter_(new MessageLogFilter(this)) {
    filter_->setSourceModel(model_);

    auto* bar = new QHBoxLayout;
    const QString level_labels[kMessageLevelCount] = {tr("Info"), tr("Warning"), tr("Error"),
                                                      tr("Fatal")};
    for (int i = 0; i < kMessageLevelCount; ++i) {
        auto* box = new QCheckBox(level_labels[i], this);
        box->setChecked(true);
        const auto level = static_cast<MessageLevel>(i);
        connect(box, &QCheckBox::toggled, this,
                [this, level](bool on) { filter_->setLevelEnabled(level, on); });
        level_boxes_[i] = box;
        bar->addWidget(box);
    }
    source_box_ = new QComboBox(this);
    source_box_->addItem(tr("All sources"), QString());
    connect(source_box_, &QComboBox::currentIndexChanged, this,
            [this](int) { filter_->setSource(source_box_->currentData().toString()); });
    bar->addWidget(source_box_);
    search_ = new QLineEdit(this);
    search_->setPlaceholderText(tr("Search"));
    search_->setClearButtonEnabled(true);
    connect(search_, &QLineEdit::textChanged, filter_, &MessageLogFilter::setText);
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
    auto* copy = new QAction(tr("Copy"), table_);
    copy->setShortcut(QKeySequence::Copy);
    copy->setShortcutContext(Qt::WidgetShortcut);
    connect(copy, &QAction::triggered, this, &MessageLogView::copySelection);
    table_->addAction(copy);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(bar);
    layout->addWidget(counts_);
    layout->addWidget(table_, 1);

    connect(model_, &MessageLogModel::countsChanged, this, &MessageLogView::updateCounts);
    connect(filter_, &MessageLogFilter::filterChanged, this, &MessageLogView::updateCounts);
    connect(model_, &MessageLogModel::sourcesChanged, this, &MessageLogView::updateSources);
    // Follow new rows only while the operator is looking at the newest ones.
    connect(filter_, &QAbstractItemModel::rowsAboutToBeInserted, this, [this] {
        QScrollBar* bar = table_->verticalScrollBar();
        const bool at_bottom = bar->value() >= bar->maximum();
        if (at_bottom)
            QMetaObject::invokeMethod(table_, &QTableView::scrollToBottom, Qt::QueuedConnection);
    });
    updateCounts();
}

void MessageLogView::addMessage(MessageLevel level, const QString& source, const QString& text,
                                const QDateTime& time) {
    model_->append(LogEntry{time, level, source, text});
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
    const int index = source_box_->findData(current);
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
