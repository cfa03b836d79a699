#include "kestrel/station/link/sim_process.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <sys/prctl.h>
#include <unistd.h>
#include <csignal>
#include <cstdio>

#include "kestrel/protocol/key_file.h"

namespace kestrel::station {

namespace {
constexpr qsizetype kTailBytes = 4096;  // stderr kept for error reports
}

SimProcess::SimProcess(QObject* parent) : QObject(parent) {
    ready_timer_.setSingleShot(true);
    connect(&ready_timer_, &QTimer::timeout, this, [this] {
        fail(tr("kestrel-onboard did not report 'listening' within %1 s")
                 .arg(config_.ready_timeout.count() / 1000.0));
        stop();
    });
    // The child must not outlive a station that is killed or crashes (a lost X display ends
    // the station without its destructors): in the forked child, before exec, ask the kernel for
    // SIGTERM when the parent dies (the daemon's normal, clean shutdown). The death signal fires
    // when the forking thread ends: QProcess forks in the thread that calls start(), the GUI
    // thread, which lives as long as the station. If the station died between fork and prctl,
    // the child is already orphaned: it ends itself. Async-signal-safe calls only.
    const pid_t station_pid = ::getpid();
    process_.setChildProcessModifier([station_pid] {
        if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || ::getppid() != station_pid) ::_exit(127);
    });
    connect(&process_, &QProcess::readyReadStandardOutput, this, &SimProcess::onStdout);
    connect(&process_, &QProcess::readyReadStandardError, this, &SimProcess::onStderr);
    connect(&process_, &QProcess::finished, this, &SimProcess::onFinished);
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error == QProcess::FailedToStart) {
            fail(tr("cannot start %1: %2").arg(config_.onboard_path, process_.errorString()));
        }
    });
}

SimProcess::~SimProcess() {
    process_.disconnect(this);
    stop();
}

QString SimProcess::defaultOnboardPath() {
    return QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("kestrel-onboard"));
}

void SimProcess::start(const SimConfig& config) {
    stop();
    config_ = config;
    announced_ = false;
    stopping_ = false;
    stdout_buffer_.clear();
    stderr_tail_.clear();
    if (!QFileInfo(config_.onboard_path).isExecutable()) {
        fail(tr("no kestrel-onboard executable at %1 (use --onboard PATH)")
                 .arg(config_.onboard_path));
        return;
    }
    dir_ = std::make_unique<QTemporaryDir>();
    if (!dir_->isValid()) {
        fail(tr("cannot create a temporary directory for the key: %1").arg(dir_->errorString()));
        return;
    }
    const std::string key = rllc::makeRandomKey();
    const QString key_path = dir_->filePath(QStringLiteral("rllc.key"));
    const rllc::KeyFileResult written = rllc::writeKeyFile(key_path.toStdString(), key);
    if (!written.ok) {
        fail(tr("cannot write the key file: %1").arg(QString::fromStdString(written.error)));
        return;
    }
    key_ = QString::fromStdString(key);
    ready_timer_.start(config_.ready_timeout);
    process_.start(config_.onboard_path,
                   {QStringLiteral("--sim"), config_.scenario, QStringLiteral("--listen"),
                    QStringLiteral("127.0.0.1:0"), QStringLiteral("--key-file"), key_path});
}

void SimProcess::stop() {
    ready_timer_.stop();
    if (process_.state() == QProcess::NotRunning) return;
    stopping_ = true;
    process_.terminate();
    if (!process_.waitForFinished(static_cast<int>(config_.stop_grace.count()))) {
        process_.kill();
        process_.waitForFinished(1000);
    }
    onStderr();  // the child's last words
}

void SimProcess::onStdout() {
    stdout_buffer_.append(process_.readAllStandardOutput());
    qsizetype nl;
    while ((nl = stdout_buffer_.indexOf('\n')) >= 0) {
        const QString line = QString::fromUtf8(stdout_buffer_.left(nl)).trimmed();
        stdout_buffer_.remove(0, nl + 1);
        if (announced_ || !line.startsWith(QLatin1String("listening "))) {
            std::fprintf(stdout, "kestrel-onboard: %s\n", qPrintable(line));
            continue;
        }
        const QString address = line.mid(10);
        const qsizetype colon = address.lastIndexOf(QLatin1Char(':'));
        bool ok = false;
        const uint port = colon > 0 ? address.mid(colon + 1).toUInt(&ok) : 0;
        if (!ok || port == 0 || port > 65535) {
            fail(tr("kestrel-onboard announced an unusable address: '%1'").arg(line));
            stop();
            return;
        }
        announced_ = true;
        ready_timer_.stop();
        emit ready(Endpoint{address.left(colon), static_cast<quint16>(port), key_});
    }
}

void SimProcess::onStderr() {
    const QByteArray bytes = process_.readAllStandardError();
    if (bytes.isEmpty()) return;
    std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stderr);
    std::fflush(stderr);
    stderr_tail_.append(bytes);
    if (stderr_tail_.size() > kTailBytes) stderr_tail_ = stderr_tail_.right(kTailBytes);
}

void SimProcess::onFinished(int code, QProcess::ExitStatus status) {
    ready_timer_.stop();
    onStderr();
    if (stopping_) return;
    fail(status == QProcess::CrashExit ? tr("kestrel-onboard crashed")
                                       : tr("kestrel-onboard exited with code %1").arg(code));
}

void SimProcess::fail(const QString& reason) {
    const QString tail = stderrTail().trimmed();
    emit failed(tail.isEmpty() ? reason : tr("%1; its stderr ends with:\n%2").arg(reason, tail));
}

}  // namespace kestrel::station
