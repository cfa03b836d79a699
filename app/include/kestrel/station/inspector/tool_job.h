// ToolJob: runs one `kestrel-tool` command (onboard/tool) as a child process and reports its
// progress, for the inspector's long offline work — the dense post-processing of a flight log
// (`postprocess LOG -o FILE --progress`) and the comparison of two inspections (`diff`). The
// station never links onboard/ code (ARCHITECTURE.md), so this work runs in the tool, as --sim
// runs the daemon; a process of its own also keeps the GUI responsive and makes cancelling
// immediate and clean (nothing half-written is ever read: callers read the output file only
// after finished()).
//
// Protocol on the child's stdout (kestrel-tool postprocess --progress): lines
//   `progress DONE TOTAL`   (DONE ≤ TOTAL, both ≥ 0)  → progress(done, total)
//   `stage NAME`                                     → stage(name)
// every other line is kept as output(). stderr's last 4 KiB are kept for the error message.
// Exactly one of finished() (exit code 0), failed(reason) (did not start, crashed, or non-zero
// exit: the reason quotes stderr's last line) or cancelled() (after cancel(): SIGTERM, then
// SIGKILL after `kill_grace`) ends each start(). GUI thread only.
#pragma once

#include <QByteArray>
#include <QObject>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <chrono>
#include <optional>

namespace kestrel::station {

struct ToolLine {
    enum class Kind { Progress, Stage } kind = Kind::Progress;
    qint64 done = 0, total = 0;  // Progress
    QString stage;               // Stage
};
// One stdout line (without its newline) as a progress or stage report; nullopt for anything else
// (including malformed reports: negative numbers, DONE > TOTAL, trailing text).
std::optional<ToolLine> parseToolLine(const QByteArray& line);

class ToolJob : public QObject {
    Q_OBJECT
  public:
    explicit ToolJob(QObject* parent = nullptr);
    ~ToolJob() override;  // kills a running child

    // kestrel-tool next to this program's own binary.
    static QString defaultToolPath();

    // Starts `tool args…`; false (and failed() emitted) when one is already running or `tool` is
    // not an executable file.
    bool start(const QString& tool, const QStringList& args);
    void cancel();  // no-op when nothing runs
    bool running() const { return process_.state() != QProcess::NotRunning; }
    QString output() const { return QString::fromUtf8(output_); }

    std::chrono::milliseconds kill_grace{2000};

  signals:
    void progress(qint64 done, qint64 total);
    void stage(const QString& name);
    void finished();
    void failed(const QString& reason);
    void cancelled();

  private:
    void onStdout();
    void onFinished(int code, QProcess::ExitStatus status);

    QProcess process_;
    QTimer kill_timer_;
    QString program_;
    QByteArray stdout_buffer_, output_, stderr_tail_;
    bool cancelling_ = false;
};

}  // namespace kestrel::station
