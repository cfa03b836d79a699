#include "kestrel/station/logs/log_download.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>

#include <algorithm>

#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"

namespace kestrel::station {
namespace {

const QString kSyncToken = QStringLiteral("kestrel-log-download");

QString verbOf(const QString& line) {
    return line.section(QLatin1Char(' '), 0, 0);
}

// OK, ERR and PONG end a command's reply; everything else is pushed or part of a reply.
bool terminal(const QString& verb) {
    return verb == QLatin1String("OK") || verb == QLatin1String("ERR") ||
           verb == QLatin1String("PONG");
}

}  // namespace

LogDownload::LogDownload(Link& link, QObject* parent) : QObject(parent), link_(link) {
    connect(&link_, &Link::lineReceived, this, &LogDownload::onLine);
    connect(&link_, &Link::lineSent, this, &LogDownload::onSent);
    connect(&link_, &Link::statusChanged, this, &LogDownload::onStatus);
}

LogDownload::~LogDownload() = default;

bool LogDownload::list() {
    return begin(Goal::List);
}

bool LogDownload::download(const QString& directory, const QStringList& names) {
    if (busy() || link_.status().state != LinkStatus::State::Connected) return false;
    if (!QDir().mkpath(directory)) {
        emit failed(tr("cannot create the folder %1").arg(directory));
        return false;
    }
    directory_ = directory;
    wanted_ = names;
    return begin(Goal::Download);
}

bool LogDownload::begin(Goal goal) {
    if (busy() || link_.status().state != LinkStatus::State::Connected) return false;
    goal_ = goal;
    cancelled_ = false;
    synced_ = false;
    outstanding_.clear();
    listing_.clear();
    list_error_.clear();
    files_.clear();
    chosen_.clear();
    finished_paths_.clear();
    current_ = 0;
    done_bytes_ = total_bytes_ = 0;
    request(Phase::Sync, QStringLiteral("PING ") + kSyncToken);
    return phase_ != Phase::Idle;
}

void LogDownload::cancel() {
    if (busy()) cancelled_ = true;
}

void LogDownload::request(Phase phase, const QString& line) {
    phase_ = phase;
    sending_ = true;
    const bool sent = link_.send(line);
    sending_ = false;
    if (!sent) fail(tr("the link is not connected"));
}

void LogDownload::onSent(const QString&) {
    if (phase_ == Phase::Idle) return;
    const bool ours = sending_;
    // The sync PING itself is matched by its token. Everything sent after it is answered after
    // its PONG, in order; what was sent before it is answered before the PONG (ignored).
    if (ours && phase_ == Phase::Sync && !synced_) return;
    outstanding_.push_back(ours);
}

void LogDownload::onStatus(const LinkStatus& status) {
    if (busy() && status.state != LinkStatus::State::Connected) {
        fail(tr("the link was lost; start again to resume"));
    }
}

void LogDownload::onLine(const QString& line) {
    if (phase_ == Phase::Idle) return;
    const QString verb = verbOf(line);
    if (!synced_) {
        if (line == QStringLiteral("PONG ") + kSyncToken) {
            synced_ = true;
            if (cancelled_) return fail(tr("cancelled"));
            request(Phase::List, QStringLiteral("LOG list"));
        }
        return;
    }
    if (!terminal(verb)) {
        // Part of the reply at the head of the queue, if that one is ours.
        if (outstanding_.empty() || !outstanding_.front()) return;
        if (phase_ == Phase::List && verb == QLatin1String("LOGFILE")) {
            // Old three-field lines and lines with facts alike (log_catalog.h); the first bad
            // line fails the list once its reply is complete.
            const rllc::ParseResult parsed = rllc::parseLine(line.toStdString());
            std::string error;
            if (!parsed.message)
                error = "malformed LOGFILE line (" + parsed.error.text + "): " + line.toStdString();
            else
                addLogFile(listing_, *parsed.message, &error);
            if (!error.empty() && list_error_.isEmpty())
                list_error_ = QString::fromStdString(error);
        } else if (phase_ == Phase::Get && verb == QLatin1String("LOGDATA")) {
            const QStringList f = line.split(QLatin1Char(' '));
            const RemoteFile& remote = files_[current_];
            if (f.size() != 4 || f[1] != remote.name || f[2].toLongLong() != file_->size()) {
                return fail(
                    tr("unexpected LOGDATA line for %1 at %2").arg(remote.name).arg(file_->size()));
            }
            const auto bytes = rllc::base64Decode(f[3].toStdString());
            if (!bytes) return fail(tr("LOGDATA with bad base64 for %1").arg(remote.name));
            if (file_->write(bytes->data(), static_cast<qint64>(bytes->size())) !=
                static_cast<qint64>(bytes->size())) {
                return fail(tr("cannot write %1: %2").arg(file_->fileName(), file_->errorString()));
            }
        }
        return;
    }
    if (outstanding_.empty()) return;  // a reply the sync did not see the request of
    const bool ours = outstanding_.front();
    outstanding_.pop_front();
    if (ours) reply(line);
}

void LogDownload::reply(const QString& line) {
    if (line.startsWith(QLatin1String("ERR "))) {
        if ((phase_ == Phase::Get || phase_ == Phase::Sum) && current_ < files_.size()) {
            // Typically the log was deleted on the vehicle since it was listed.
            return fail(tr("%1 can no longer be fetched from the vehicle (deleted since it was "
                           "listed?): %2")
                            .arg(files_[current_].name, line.mid(4)));
        }
        return fail(tr("the daemon refused: %1").arg(line.mid(4)));
    }
    if (cancelled_) return fail(tr("cancelled"));
    const QStringList w = line.split(QLatin1Char(' '));  // OK LOG <action> ...
    if (w.size() < 3 || w[0] != QLatin1String("OK") || w[1] != QLatin1String("LOG")) {
        return fail(tr("unexpected reply: %1").arg(line));
    }
    switch (phase_) {
        case Phase::List:
            return listDone();
        case Phase::Get:
            emit progress(files_[current_].name, file_->size(), files_[current_].size);
            emitOverall(file_->size());
            return getMore();
        case Phase::Sum: {
            const QString last = w.last();
            if (last.startsWith(QLatin1String("pending="))) {
                const RemoteFile& f = files_[current_];
                return request(Phase::Sum,
                               QStringLiteral("LOG sum %1 0 %2").arg(f.name).arg(f.size));
            }
            if (!last.startsWith(QLatin1String("sha256="))) {
                return fail(tr("unexpected reply: %1").arg(line));
            }
            return verify(last.mid(7));
        }
        case Phase::Idle:
        case Phase::Sync:
            return;
    }
}

void LogDownload::listDone() {
    if (!list_error_.isEmpty()) return fail(list_error_);
    logs_ = listing_;
    if (goal_ == Goal::List) {
        phase_ = Phase::Idle;
        emit listed(logs_);
        return;
    }
    chooseFiles();
}

void LogDownload::chooseFiles() {
    QStringList names = wanted_;
    if (names.isEmpty()) {
        const auto pick = preselected();
        if (!pick) {
            return fail(logs_.empty() ? tr("the daemon has no black-box log")
                                      : tr("no log on the vehicle is known to hold a flight; "
                                           "choose one by name"));
        }
        names << QString::fromStdString(logs_[*pick].name);
    }
    for (const QString& name : names) {
        const auto it = std::find_if(logs_.begin(), logs_.end(), [&](const RemoteLog& l) {
            return QString::fromStdString(l.name) == name;
        });
        if (it == logs_.end())
            return fail(tr("the vehicle no longer lists the log %1 (deleted since it was "
                           "listed?)")
                            .arg(name));
        if (!it->complete())
            return fail(tr("the vehicle lists only one of the two files of the log %1").arg(name));
        const int index = static_cast<int>(chosen_.size());
        chosen_ << name;
        files_.push_back(
            {name + QStringLiteral(".kbb"), static_cast<qint64>(it->main_size), index});
        if (it->has_wal)  // a finished log is one file
            files_.push_back(
                {name + QStringLiteral(".kbb-wal"), static_cast<qint64>(it->wal_size), index});
        total_bytes_ += static_cast<qint64>(it->size());
    }
    current_ = 0;
    nextFile();
}

void LogDownload::emitOverall(qint64 current_bytes) {
    emit overallProgress(done_bytes_ + current_bytes, total_bytes_);
}

void LogDownload::nextFile() {
    if (current_ == files_.size()) return finish();
    const RemoteFile& remote = files_[current_];
    file_ = std::make_unique<QFile>(QDir(directory_).filePath(remote.name));
    // Resume from what is there, unless it cannot be a prefix of the remote file.
    QIODevice::OpenMode mode = QIODevice::WriteOnly | QIODevice::Append;
    if (QFileInfo(*file_).size() > remote.size) mode = QIODevice::WriteOnly | QIODevice::Truncate;
    if (!file_->open(mode)) {
        return fail(tr("cannot write %1: %2").arg(file_->fileName(), file_->errorString()));
    }
    getMore();
}

void LogDownload::getMore() {
    const RemoteFile& remote = files_[current_];
    const qint64 have = file_->size();
    if (have < remote.size) {
        const qint64 want = std::min(kChunkBytes, remote.size - have);
        return request(Phase::Get,
                       QStringLiteral("LOG get %1 %2 %3").arg(remote.name).arg(have).arg(want));
    }
    file_->close();
    request(Phase::Sum, QStringLiteral("LOG sum %1 0 %2").arg(remote.name).arg(remote.size));
}

void LogDownload::verify(const QString& sha256_hex) {
    const RemoteFile& remote = files_[current_];
    QFile local(file_->fileName());
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!local.open(QIODevice::ReadOnly) || !hash.addData(&local) || local.size() != remote.size) {
        return fail(tr("cannot read back %1").arg(local.fileName()));
    }
    local.close();
    if (QString::fromLatin1(hash.result().toHex()) != sha256_hex) {
        QFile::remove(local.fileName());
        return fail(tr("%1: checksum mismatch (SHA-256 of the local copy differs from the "
                       "daemon's); the local copy was removed, start again")
                        .arg(remote.name));
    }
    done_bytes_ += remote.size;
    const bool log_done = current_ + 1 == files_.size() || files_[current_ + 1].log != remote.log;
    if (log_done) {
        const QString main =
            QDir(directory_).filePath(chosen_[remote.log] + QStringLiteral(".kbb"));
        finished_paths_ << main;
        emit logFinished(main);
    }
    ++current_;
    emitOverall(0);
    nextFile();
}

void LogDownload::fail(const QString& reason) {
    if (phase_ == Phase::Idle) return;
    phase_ = Phase::Idle;
    if (file_) file_->close();  // what was written stays: the next start resumes from it
    emit failed(reason);
}

void LogDownload::finish() {
    phase_ = Phase::Idle;
    emit finished(finished_paths_);
}

}  // namespace kestrel::station
