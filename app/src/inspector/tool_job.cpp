#include "kestrel/station/inspector/tool_job.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace kestrel::station {

namespace {
constexpr qsizetype kStderrTail = 4096;

std::optional<qint64> parseCount(const QByteArray& s) {
    bool ok = false;
    const qint64 v = s.toLongLong(&ok);
    if (!ok || v < 0 || s.startsWith('+')) return std::nullopt;
    return v;
}
}  // namespace

std::optional<ToolLine> parseToolLine(const QByteArray& line) {
    const QList<QByteArray> words = line.trimmed().split(' ');
    if (words.size() == 3 && words[0] == "progress") {
        const auto done = parseCount(words[1]), total = parseCount(words[2]);
        if (!done || !total || *done > *total) return std::nullopt;
        ToolLine l;
        l.kind = ToolLine::Kind::Progress;
        l.done = *done;
        l.total = *total;
        return l;
    }
    if (words.size() == 2 && words[0] == "stage" && !words[1].isEmpty()) {
        ToolLine l;
        l.kind = ToolLine::Kind::Stage;
        l.stage = QString::fromUtf8(words[1]);
        return l;
    }
    return std::nullopt;
}

ToolJob::ToolJob(QObject* parent) : QObject(parent) {
    kill_timer_.setSingleShot(true);
    connect(&kill_timer_, &QTimer::timeout, this, [this] {
        if (running()) process_.kill();
    });
    connect(&process_, &QProcess::readyReadStandardOutput, this, &ToolJob::onStdout);
    connect(&process_, &QProcess::readyReadStandardError, this, [this] {
        stderr_tail_ += process_.readAllStandardError();
        if (stderr_tail_.size() > kStderrTail) stderr_tail_ = stderr_tail_.right(kStderrTail);
    });
    connect(&process_, &QProcess::finished, this, &ToolJob::onFinished);
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
        if (e == QProcess::FailedToStart)
            emit failed(tr("cannot start %1: %2").arg(program_, process_.errorString()));
    });
}

ToolJob::~ToolJob() {
    process_.disconnect(this);
    if (running()) {
        process_.kill();
        process_.waitForFinished(3000);
    }
}

QString ToolJob::defaultToolPath() {
    return QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("kestrel-tool"));
}

bool ToolJob::start(const QString& tool, const QStringList& args) {
    if (running()) {
        emit failed(tr("another job is still running"));
        return false;
    }
    program_ = tool;
    if (!QFileInfo(tool).isExecutable()) {
        emit failed(tr("no kestrel-tool executable at %1").arg(tool));
        return false;
    }
    stdout_buffer_.clear();
    output_.clear();
    stderr_tail_.clear();
    cancelling_ = false;
    process_.start(tool, args);
    return true;
}

void ToolJob::cancel() {
    if (!running() || cancelling_) return;
    cancelling_ = true;
    process_.terminate();
    kill_timer_.start(kill_grace);
}

void ToolJob::onStdout() {
    stdout_buffer_ += process_.readAllStandardOutput();
    qsizetype nl;
    while ((nl = stdout_buffer_.indexOf('\n')) >= 0) {
        const QByteArray line = stdout_buffer_.left(nl);
        stdout_buffer_.remove(0, nl + 1);
        if (const auto l = parseToolLine(line)) {
            if (cancelling_) continue;  // reports after cancel() would move a bar being reset
            if (l->kind == ToolLine::Kind::Progress)
                emit progress(l->done, l->total);
            else
                emit stage(l->stage);
        } else {
            output_ += line + '\n';
        }
    }
}

void ToolJob::onFinished(int code, QProcess::ExitStatus status) {
    kill_timer_.stop();
    onStdout();
    output_ += stdout_buffer_;
    stdout_buffer_.clear();
    if (cancelling_) {
        cancelling_ = false;
        emit cancelled();
        return;
    }
    if (status == QProcess::NormalExit && code == 0) {
        emit finished();
        return;
    }
    const QList<QByteArray> lines = stderr_tail_.trimmed().split('\n');
    const QString last = lines.isEmpty() ? QString() : QString::fromUtf8(lines.last()).trimmed();
    if (status != QProcess::NormalExit)
        emit failed(tr("%1 crashed%2")
                        .arg(QFileInfo(program_).fileName(),
                             last.isEmpty() ? QString() : QStringLiteral(": ") + last));
    else
        emit failed(tr("%1 exited with code %2%3")
                        .arg(QFileInfo(program_).fileName())
                        .arg(code)
                        .arg(last.isEmpty() ? QString() : QStringLiteral(": ") + last));
}

}  // namespace kestrel::station
