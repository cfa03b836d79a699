#include "kestrel/widgets/message_log_filter.h"

namespace kestrel::widgets {

MessageLogFilter::MessageLogFilter(QObject* parent) : QSortFilterProxyModel(parent) {}

void MessageLogFilter::setLevelEnabled(MessageLevel level, bool enabled) {
    const unsigned bit = 1u << static_cast<unsigned>(level);
    const unsigned next = enabled ? (levels_ | bit) : (levels_ & ~bit);
    if (next == levels_) return;
    levels_ = next;
    changed();
}

bool MessageLogFilter::levelEnabled(MessageLevel level) const {
    return (levels_ >> static_cast<unsigned>(level)) & 1u;
}

void MessageLogFilter::setMinimumLevel(MessageLevel level) {
    unsigned next = 0;
    for (int i = static_cast<int>(level); i < kMessageLevelCount; ++i)
        next |= 1u << i;
    if (next == levels_) return;
    levels_ = next;
    changed();
}

void MessageLogFilter::setSource(const QString& source) {
    if (source == source_) return;
    source_ = source;
    changed();
}

void MessageLogFilter::setText(const QString& text) {
    if (text == text_) return;
    text_ = text;
    changed();
}

void MessageLogFilter::setTab(int index) {
    if (index < 0 || index >= static_cast<int>(messageTabs().size())) index = 0;
    if (index == tab_) return;
    tab_ = index;
    changed();
}

void MessageLogFilter::changed() {
    invalidateFilter();
    emit filterChanged();
}

bool MessageLogFilter::filterAcceptsRow(int source_row, const QModelIndex& source_parent) const {
    const QAbstractItemModel* model = sourceModel();
    const QModelIndex index = model->index(source_row, MessageLogModel::TextColumn, source_parent);
    const int level = model->data(index, MessageLogModel::LevelRole).toInt();
    if (!((levels_ >> level) & 1u)) return false;
    const QString source = model->data(index, MessageLogModel::SourceRole).toString();
    const auto& tab = messageTabs()[static_cast<std::size_t>(tab_)];
    if (!tabAccepts(tab, static_cast<MessageLevel>(level), source)) return false;
    if (!source_.isEmpty() && source.compare(source_, Qt::CaseInsensitive) != 0) return false;
    if (!text_.isEmpty()) {
        const QString text = model->data(index, Qt::DisplayRole).toString();
        if (!text.contains(text_, Qt::CaseInsensitive) &&
            !source.contains(text_, Qt::CaseInsensitive)) {
            return false;
        }
    }
    return true;
}

}  // namespace kestrel::widgets
