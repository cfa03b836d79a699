#include "kestrel/widgets/rllc_console.h"

#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QCompleter>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QStandardItemModel>
#include <QTextBlock>
#include <QTextCursor>
#include <QVBoxLayout>

namespace kestrel::widgets {

namespace {

bool isTelemetry(const QString& line) {
    return line.startsWith(QLatin1String("TEL"), Qt::CaseInsensitive) &&
           (line.size() == 3 || line.at(3) == QLatin1Char(' '));
}

QColor colourOf(RllcConsole::Direction d) {
    switch (d) {
        case RllcConsole::Direction::Tx:
            return QColor(0, 70, 200);
        case RllcConsole::Direction::Rx:
            return QColor(0, 130, 40);
        case RllcConsole::Direction::Local:
            return QColor(120, 120, 120);
    }
    return Qt::black;
}

}  // namespace

RllcConsole::RllcConsole(QWidget* parent, int max_lines)
    : QWidget(parent), max_lines_(std::max(1, max_lines)) {
    view_ = new QPlainTextEdit(this);
    view_->setReadOnly(true);
    view_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    view_->setMaximumBlockCount(max_lines_);
    view_->setLineWrapMode(QPlainTextEdit::NoWrap);
    view_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    view_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(view_, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
        QMenu* menu = view_->createStandardContextMenu(pos);
        QAction* all = menu->addAction(tr("Copy all"));  // built per click: always current
        connect(all, &QAction::triggered, this,
                [this] { QApplication::clipboard()->setText(view_->toPlainText()); });
        menu->exec(view_->viewport()->mapToGlobal(pos));
        delete menu;
    });
    connect(view_->verticalScrollBar(), &QScrollBar::valueChanged, this, [this](int value) {
        if (scrolling_) return;
        // The operator scrolled: follow only while at the bottom.
        follow_->setChecked(value >= view_->verticalScrollBar()->maximum());
    });

    follow_ = new QCheckBox(this);
    follow_->setChecked(true);
    connect(follow_, &QCheckBox::toggled, this, [this](bool on) {
        if (on) scrollToEnd();
    });
    show_tel_ = new QCheckBox(this);
    show_tel_->setChecked(false);
    connect(show_tel_, &QCheckBox::toggled, this, [this] { rebuild(); });
    hidden_label_ = new QLabel(this);

    command_ = new QLineEdit(this);
    command_->installEventFilter(this);
    connect(command_, &QLineEdit::returnPressed, this, &RllcConsole::submit);
    connect(command_, &QLineEdit::textChanged, this, &RllcConsole::updateHint);
    completer_ = new QCompleter(new QStandardItemModel(this), this);
    completer_->setCaseSensitivity(Qt::CaseInsensitive);
    completer_->setCompletionMode(QCompleter::PopupCompletion);
    command_->setCompleter(completer_);

    auto* options = new QHBoxLayout;
    options->addWidget(follow_);
    options->addWidget(show_tel_);
    options->addWidget(hidden_label_, 1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(options);
    layout->addWidget(view_, 1);
    layout->addWidget(command_);
    hint_ = new QLabel(this);
    hint_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    hint_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    layout->addWidget(hint_);
    retranslateUi();
}

void RllcConsole::retranslateUi() {
    follow_->setText(tr("Follow"));
    follow_->setToolTip(tr("Keep the newest line in view"));
    show_tel_->setText(tr("Show TEL"));
    show_tel_->setToolTip(tr("Show the telemetry lines (25 Hz)"));
    command_->setPlaceholderText(tr("RLLC command, e.g. PING"));
    updateHiddenLabel();
}

void RllcConsole::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

void RllcConsole::setVerbHints(const QHash<QString, QString>& hints) {
    hints_ = hints;
    auto* model = static_cast<QStandardItemModel*>(completer_->model());
    for (int r = 0; r < model->rowCount(); ++r) {
        QStandardItem* item = model->item(r);
        item->setToolTip(hints_.value(item->text().toUpper()));
    }
    updateHint();
}

QString RllcConsole::currentHint() const {
    return hint_->text();
}

void RllcConsole::updateHint() {
    const QString text = command_->text().trimmed();
    const QString verb = text.section(QLatin1Char(' '), 0, 0).toUpper();
    const QString hint = hints_.value(verb);
    hint_->setText(hint);
    command_->setToolTip(hint);
}

QString RllcConsole::formatLine(Direction direction, const QString& line, const QDateTime& time) {
    const char* dir = direction == Direction::Tx ? "TX" : direction == Direction::Rx ? "RX" : "--";
    return QStringLiteral("%1 %2 %3")
        .arg(time.toString(QStringLiteral("hh:mm:ss.zzz")), QLatin1String(dir), line);
}

void RllcConsole::appendLine(Direction direction, const QString& line, const QDateTime& time) {
    Line entry{direction, line, time, direction == Direction::Rx && isTelemetry(line)};
    if (static_cast<int>(lines_.size()) >= max_lines_) {
        // A hidden TEL line leaving the history is no longer "hidden but kept".
        if (lines_.front().telemetry && !show_tel_->isChecked() && hidden_tel_ > 0) --hidden_tel_;
        lines_.pop_front();
    }
    lines_.push_back(entry);
    if (entry.telemetry && !show_tel_->isChecked()) {
        ++hidden_tel_;
        updateHiddenLabel();
        return;
    }
    display(entry);
}

void RllcConsole::display(const Line& line) {
    QTextCharFormat format;
    format.setForeground(colourOf(line.direction));
    QTextCursor cursor(view_->document());
    cursor.movePosition(QTextCursor::End);
    scrolling_ = true;
    const int old_value = view_->verticalScrollBar()->value();
    if (!view_->document()->isEmpty()) cursor.insertBlock();
    cursor.insertText(formatLine(line.direction, line.text, line.time), format);
    if (follow_->isChecked()) {
        view_->verticalScrollBar()->setValue(view_->verticalScrollBar()->maximum());
    } else {
        view_->verticalScrollBar()->setValue(old_value);
    }
    scrolling_ = false;
}

void RllcConsole::rebuild() {
    scrolling_ = true;
    view_->clear();
    scrolling_ = false;
    hidden_tel_ = 0;
    const bool show_tel = show_tel_->isChecked();
    for (const Line& line : lines_) {
        if (line.telemetry && !show_tel) {
            ++hidden_tel_;
        } else {
            display(line);
        }
    }
    updateHiddenLabel();
    if (follow_->isChecked()) scrollToEnd();
}

void RllcConsole::clear() {
    lines_.clear();
    rebuild();
}

void RllcConsole::setVerbs(const QStringList& verbs) {
    auto* model = static_cast<QStandardItemModel*>(completer_->model());
    model->clear();
    for (const QString& verb : verbs) {
        auto* item = new QStandardItem(verb);
        item->setToolTip(hints_.value(verb.toUpper()));
        model->appendRow(item);
    }
}

void RllcConsole::setShowTelemetry(bool show) {
    show_tel_->setChecked(show);
}
bool RllcConsole::showTelemetry() const {
    return show_tel_->isChecked();
}
void RllcConsole::setFollowTail(bool follow) {
    follow_->setChecked(follow);
}
bool RllcConsole::followTail() const {
    return follow_->isChecked();
}

QString RllcConsole::visibleText() const {
    return view_->toPlainText();
}

void RllcConsole::updateHiddenLabel() {
    hidden_label_->setText(
        show_tel_->isChecked() ? QString() : tr("%n TEL line(s) hidden", nullptr, hidden_tel_));
}

void RllcConsole::scrollToEnd() {
    scrolling_ = true;
    view_->verticalScrollBar()->setValue(view_->verticalScrollBar()->maximum());
    scrolling_ = false;
}

void RllcConsole::submit() {
    if (completer_->popup()->isVisible()) return;  // Enter picked a completion
    const QString text = command_->text().trimmed();
    if (text.isEmpty()) return;
    if (history_.isEmpty() || history_.back() != text) history_.append(text);
    history_pos_ = static_cast<int>(history_.size());
    draft_.clear();
    command_->clear();
    emit commandEntered(text);
}

void RllcConsole::browseHistory(int step) {
    if (history_.isEmpty()) return;
    const int size = static_cast<int>(history_.size());
    if (history_pos_ == size) draft_ = command_->text();
    const int next = std::clamp(history_pos_ + step, 0, size);
    if (next == history_pos_) return;
    history_pos_ = next;
    command_->setText(history_pos_ == size ? draft_ : history_.at(history_pos_));
}

bool RllcConsole::eventFilter(QObject* watched, QEvent* event) {
    if (watched == command_ && event->type() == QEvent::KeyPress) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Up) {
            browseHistory(-1);
            return true;
        }
        if (key->key() == Qt::Key_Down) {
            browseHistory(+1);
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace kestrel::widgets
