// LogDownload: fetches one black-box log from the daemon over the station's Link with the RLLC
// `LOG` verb (protocol/RLLC.md §5.8) into a local folder — both files, NAME.kbb and NAME.kbb-wal,
// under their own names, so the result opens with the black-box reader or `sqlite3 -readonly`.
//
// - Resumable: a file already partly present in the folder (an interrupted download) continues
//   from its local size; a local file longer than the daemon's is started again.
// - Verified: after each file, `LOG sum NAME 0 SIZE` (polled while the daemon says pending) must
//   equal the SHA-256 of the local file; on a mismatch the local file is removed (a retry starts
//   clean) and the download fails.
// - The log being recorded downloads as its committed prefix (the sizes of `LOG list`, which are
//   final); downloading it again later resumes and fetches what was added.
// - Replies are matched to requests exactly: RLLC answers every line with one OK/ERR/PONG, in
//   order (§6). The download first sends `PING kestrel-log-download` and ignores the replies to
//   what was sent before its PONG; after that it counts every line sent on the link (lineSent),
//   so the station may go on sending other commands while it downloads.
// - One request at a time, ≤ 128 KiB each: the daemon's I/O thread is never held for long.
// GUI thread only.
#pragma once

#include <QFile>
#include <QObject>
#include <QString>

#include <deque>
#include <memory>
#include <vector>

#include "kestrel/station/link.h"

namespace kestrel::station {

class LogDownload : public QObject {
    Q_OBJECT
  public:
    static constexpr qint64 kChunkBytes = 128 * 1024;  // per LOG get (the daemon's maximum)

    explicit LogDownload(Link& link, QObject* parent = nullptr);
    ~LogDownload() override;

    // Downloads the log `name` (the file name without .kbb, e.g. "kestrel-20261214-170512";
    // empty = the newest the daemon lists) into `directory` (created if missing). False, with
    // nothing started, when busy or the link is not connected.
    bool start(const QString& directory, const QString& name = {});
    void cancel();  // stops after the reply in flight; emits failed("cancelled")
    bool busy() const { return phase_ != Phase::Idle; }

  signals:
    void progress(const QString& file, qint64 bytes, qint64 total);
    void finished(const QString& main_path);  // both files complete and verified
    void failed(const QString& reason);

  private:
    enum class Phase { Idle, Sync, List, Get, Sum };
    struct RemoteFile {
        QString name;
        qint64 size = 0;
    };

    void onLine(const QString& line);
    void onSent(const QString& line);
    void onStatus(const LinkStatus& status);
    void reply(const QString& line);  // a terminal reply (OK/ERR/PONG) to our request
    void request(Phase phase, const QString& line);
    void chooseFiles();
    void nextFile();
    void getMore();
    void verify(const QString& sha256_hex);
    void fail(const QString& reason);
    void finish();

    Link& link_;
    Phase phase_ = Phase::Idle;
    QString directory_, wanted_;
    bool cancelled_ = false;
    bool sending_ = false;          // inside our own link_.send(): the sent line is ours
    bool synced_ = false;           // the sync PONG has arrived
    std::deque<bool> outstanding_;  // per line sent since the sync PING: is it ours?
    std::vector<RemoteFile> listed_;
    std::vector<RemoteFile> files_;  // the chosen log's files, main file first
    std::size_t current_ = 0;
    std::unique_ptr<QFile> file_;  // the local file being written
};

}  // namespace kestrel::station
