// SimProcess: `kestrel-station --sim` — runs `kestrel-onboard --sim SCENARIO --listen 127.0.0.1:0
// --key-file K` as a child, with a fresh random key written (mode 0600) into a private temporary
// directory. The daemon announces its port with one stdout line `listening <addr>:<port>`; when it
// arrives, ready() gives the endpoint to connect to. The child's stderr is forwarded to ours (and
// its tail kept for error reports). Without the line within `ready_timeout` (15 s), or if the child
// dies, failed() says why, with the stderr tail. stop() (also on destruction) sends SIGTERM and
// kills the child after 3 s. A station that is killed or crashes takes its child with it: the
// child is started with PR_SET_PDEATHSIG (SIGTERM, the daemon's clean shutdown), so it ends
// within moments of the station's death instead of living on as an orphan that holds a port.
// GUI thread only (the death signal is tied to the thread that started the child).
#pragma once

#include <QByteArray>
#include <QObject>
#include <QProcess>
#include <QString>
#include <QTemporaryDir>
#include <QTimer>

#include <chrono>
#include <memory>

#include "kestrel/station/link/link.h"

namespace kestrel::station {

struct SimConfig {
    QString onboard_path;  // the kestrel-onboard binary
    QString scenario = QStringLiteral("arena");
    std::chrono::milliseconds ready_timeout{15000};
    std::chrono::milliseconds stop_grace{3000};  // SIGTERM → SIGKILL
};

class SimProcess : public QObject {
    Q_OBJECT
  public:
    explicit SimProcess(QObject* parent = nullptr);
    ~SimProcess() override;

    // kestrel-onboard next to this program's own binary.
    static QString defaultOnboardPath();

    void start(const SimConfig& config);
    void stop();
    bool running() const { return process_.state() != QProcess::NotRunning; }
    QString stderrTail() const { return QString::fromUtf8(stderr_tail_); }

  signals:
    void ready(const kestrel::station::Endpoint& endpoint);
    void failed(const QString& reason);  // never started, no `listening` line, or died

  private:
    void onStdout();
    void onStderr();
    void onFinished(int code, QProcess::ExitStatus status);
    void fail(const QString& reason);

    SimConfig config_;
    std::unique_ptr<QTemporaryDir> dir_;
    QString key_;
    QProcess process_;
    QTimer ready_timer_;
    QByteArray stdout_buffer_;
    QByteArray stderr_tail_;
    bool announced_ = false;
    bool stopping_ = false;
};

}  // namespace kestrel::station

Q_DECLARE_METATYPE(kestrel::station::Endpoint)
