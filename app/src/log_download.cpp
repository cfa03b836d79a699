#include "kestrel/station/log_download.h"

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

QString baseName(const QString& file) {
    if (file.endsWith(QLatin1String(".kbb-wal"))) return file.chopped(8);
    if (file.endsWith(QLatin1String(".kbb"))) return file.chopped(4);
    return {};
}

}  // namespace

LogDownload::LogDownload(Link& link, QObject* parent) : QObject(parent), link_(link) {
    connect(&link_, &Link::lineReceived, this, &LogDownload::onLine);
    connect(&link_, &Link::lineSent, this, &LogDownload::onSent);
    connect(&link_, &Link::statusChanged, this, &LogDownload::onStatus);
}

LogDownload::~LogDownload() = default;

bool LogDownload::start(const QString& directory, const QString& name) {
    if (busy() || link_.status().state != LinkStatus::State::Connected) return false;
    if (!QDir().mkpath(directory)) {
        emit failed(tr("cannot create the folder %1").arg(directory));
        return false;
    }
    directory_ = directory;
    wanted_ = name;
    cancelled_ = false;
    synced_ = false;
    outstanding_.clear();
    listed_.clear();
    files_.clear();
    current_ = 0;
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
            const QStringList f = line.split(QLatin1Char(' '));
            bool ok = false;
            const qint64 size = f.size() == 4 ? f[2].toLongLong(&ok) : -1;
            if (!ok || size < 0) return fail(tr("malformed LOGFILE line: %1").arg(line));
            listed_.push_back({f[1], size});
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
        return fail(tr("the daemon refused: %1").arg(line.mid(4)));
    }
    if (cancelled_) return fail(tr("cancelled"));
    const QStringList w = line.split(QLatin1Char(' '));  // OK LOG <action> ...
    if (w.size() < 3 || w[0] != QLatin1String("OK") || w[1] != QLatin1String("LOG")) {
        return fail(tr("unexpected reply: %1").arg(line));
    }
    switch (phase_) {
        case Phase::List:
            return chooseFiles();
        case Phase::Get:
            emit progress(files_[current_].name, file_->size(), files_[current_].size);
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

void LogDownload::chooseFiles() {
    QString name = wanted_;
    if (name.isEmpty()) {
        for (const auto& f : listed_)  // listed oldest first
            if (!baseName(f.name).isEmpty()) name = baseName(f.name);
    }
    if (name.isEmpty()) return fail(tr("the daemon has no black-box log"));
    for (const QString& suffix : {QStringLiteral(".kbb"), QStringLiteral(".kbb-wal")}) {
        const auto it = std::find_if(listed_.begin(), listed_.end(),
                                     [&](const RemoteFile& f) { return f.name == name + suffix; });
        if (it == listed_.end()) return fail(tr("the daemon lists no %1").arg(name + suffix));
        files_.push_back(*it);
    }
    current_ = 0;
    nextFile();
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
    ++current_;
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
    emit finished(QDir(directory_).filePath(files_.front().name));
}

}  // namespace kestrel::station
