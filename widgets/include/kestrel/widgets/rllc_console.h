// RllcConsole: every RLLC line that went over the link, with time (hh:mm:ss.zzz) and direction
// (TX blue, RX green, local notes grey), and a command line.
//
// - Read-only, selectable; Ctrl+C copies the selection, the context menu adds "Copy all".
// - Follow tail: new lines scroll into view unless the box is unticked; scrolling up unticks it,
//   scrolling back to the bottom ticks it again.
// - Bounded: the newest maxLines() lines are kept (default 20 000), so 25 Hz TEL keeps memory flat.
// - TEL lines (the 25 Hz telemetry push) are hidden unless "Show TEL" is ticked; hidden ones are
//   still kept in the history and counted, and appear when the box is ticked.
// - Command line: history with Up/Down (kept for the widget's lifetime), case-insensitive
//   completion of the verbs given to setVerbs(). Enter emits commandEntered(text) verbatim.
// - Argument hints: while the first word of the command line is a verb given to setVerbHints()
//   (case-insensitive), its synopsis (e.g. "GOTO <x:m> <y:m> <z:m> — fly to a world position")
//   shows in a line under the command line and as its tooltip; the completion popup's tooltips too.
// - Retranslates itself on QEvent::LanguageChange.
// The widget does not know RLLC beyond the word "TEL"; it displays what appendLine() gives it.
// GUI thread only.
#pragma once

#include <QDateTime>
#include <QHash>
#include <QStringList>
#include <QWidget>

#include <deque>

class QCheckBox;
class QCompleter;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace kestrel::widgets {

class RllcConsole : public QWidget {
    Q_OBJECT
  public:
    enum class Direction { Tx, Rx, Local };
    Q_ENUM(Direction)

    explicit RllcConsole(QWidget* parent = nullptr, int max_lines = 20000);

    void appendLine(Direction direction, const QString& line,
                    const QDateTime& time = QDateTime::currentDateTime());
    void setVerbs(const QStringList& verbs);  // completion candidates for the command line
    // verb (upper case) → one-line synopsis shown while typing that verb.
    void setVerbHints(const QHash<QString, QString>& hints);
    QString currentHint() const;  // the synopsis shown now, "" when none
    void clear();

    void setShowTelemetry(bool show);
    bool showTelemetry() const;
    void setFollowTail(bool follow);
    bool followTail() const;

    int maxLines() const { return max_lines_; }
    int lineCount() const { return static_cast<int>(lines_.size()); }  // kept, shown or not
    int hiddenTelemetryCount() const { return hidden_tel_; }           // TEL lines not shown
    QString visibleText() const;                                       // what the view shows
    QStringList history() const { return history_; }

    QLineEdit* commandLine() const { return command_; }
    QCompleter* completer() const { return completer_; }
    QPlainTextEdit* view() const { return view_; }

    static QString formatLine(Direction direction, const QString& line, const QDateTime& time);

  signals:
    void commandEntered(const QString& command);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    struct Line {
        Direction direction;
        QString text;
        QDateTime time;
        bool telemetry;
    };

    void display(const Line& line);
    void rebuild();
    void submit();
    void browseHistory(int step);
    void updateHiddenLabel();
    void scrollToEnd();
    void retranslateUi();
    void updateHint();

    int max_lines_;
    std::deque<Line> lines_;
    int hidden_tel_ = 0;
    bool scrolling_ = false;  // our own scrolling, not the user's

    QStringList history_;
    int history_pos_ = 0;  // == history_.size() while editing a new line
    QString draft_;

    QPlainTextEdit* view_ = nullptr;
    QCheckBox* follow_ = nullptr;
    QCheckBox* show_tel_ = nullptr;
    QLabel* hidden_label_ = nullptr;
    QLineEdit* command_ = nullptr;
    QCompleter* completer_ = nullptr;
    QLabel* hint_ = nullptr;
    QHash<QString, QString> hints_;
};

}  // namespace kestrel::widgets
