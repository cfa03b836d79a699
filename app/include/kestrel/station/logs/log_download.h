// LogDownload: lists the daemon's black-box logs and fetches the chosen ones over the station's
// Link with the RLLC `LOG` verb (protocol/RLLC.md §5.8) into a local folder — both files of each,
// NAME.kbb and NAME.kbb-wal, under their own names, so each opens with the black-box reader or
// `sqlite3 -readonly`. Headless: the chooser dialog (log_chooser_dialog.h) is one user of it.
//
// - list(): `LOG list` → listed(logs): one RemoteLog per log (log_catalog.h) with what the
//   daemon's recorder says it holds, and preselected() = the most recent log holding a flight.
// - download(directory, names): lists again (sizes of the log being recorded grow; a log that
//   is no longer listed fails at once, with its name), then fetches each log in turn; names
//   empty = the preselected log (the flight that landed last, not the log opened after it).
// - Resumable: a file already partly present in the folder (an interrupted download) continues
//   from its local size; a local file longer than the daemon's is started again.
// - Verified: after each file, `LOG sum NAME 0 SIZE` (polled while the daemon says pending) must
//   equal the SHA-256 of the local file; on a mismatch the local file is removed (a retry starts
//   clean) and the download fails.
// - The log being recorded downloads as its committed prefix (the sizes of `LOG list`, which are
//   final); downloading it again later resumes and fetches what was added.
// - Replies are matched to requests exactly: RLLC answers every line with one OK/ERR/PONG, in
//   order (§6). Each operation first sends `PING kestrel-log-download` and ignores the replies to
//   what was sent before its PONG; after that it counts every line sent on the link (lineSent),
//   so the station may go on sending other commands while it downloads.
// - One request at a time, ≤ 128 KiB each: the daemon's I/O thread is never held for long.
// - A failure stops the operation: logs already finished stay finished (logFinished was emitted),
//   the file in progress stays partial for a resume.
// GUI thread only.
#pragma once

#include <QFile>
#include <QObject>
#include <QString>
#include <QStringList>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "kestrel/station/link/link.h"
#include "kestrel/station/logs/log_catalog.h"

namespace kestrel::station {

class LogDownload : public QObject {
    Q_OBJECT
  public:
    static constexpr qint64 kChunkBytes = 128 * 1024;  // per LOG get (the daemon's maximum)

    explicit LogDownload(Link& link, QObject* parent = nullptr);
    ~LogDownload() override;

    // Asks the daemon for its logs; listed() or failed(). False, with nothing started, when busy
    // or the link is not connected.
    bool list();
    // Downloads the logs `names` (base names without .kbb, e.g. "kestrel-20261214-170512"; in
    // this order) into `directory` (created if missing); empty = the preselected log. False,
    // with nothing started, when busy, the link is not connected or the folder cannot be made.
    bool download(const QString& directory, const QStringList& names = {});
    void cancel();  // stops after the reply in flight; emits failed("cancelled")
    bool busy() const { return phase_ != Phase::Idle; }

    // The last list received (also the one download() fetched), in the daemon's order (oldest
    // first), and the index of the log to offer first (preselectLog), if any.
    const std::vector<RemoteLog>& logs() const { return logs_; }
    std::optional<std::size_t> preselected() const { return preselectLog(logs_); }

  signals:
    void listed(const std::vector<kestrel::station::RemoteLog>& logs);
    void progress(const QString& file, qint64 bytes, qint64 total);  // the file being fetched
    void overallProgress(qint64 bytes, qint64 total);                // all files of the chosen logs
    void logFinished(const QString& main_path);    // one log complete and verified
    void finished(const QStringList& main_paths);  // every chosen log, in order
    void failed(const QString& reason);

  private:
    enum class Phase { Idle, Sync, List, Get, Sum };
    enum class Goal { List, Download };
    struct RemoteFile {
        QString name;
        qint64 size = 0;
        int log = 0;  // index into chosen_
    };

    bool begin(Goal goal);
    void onLine(const QString& line);
    void onSent(const QString& line);
    void onStatus(const LinkStatus& status);
    void reply(const QString& line);  // a terminal reply (OK/ERR/PONG) to our request
    void request(Phase phase, const QString& line);
    void listDone();
    void chooseFiles();
    void nextFile();
    void getMore();
    void verify(const QString& sha256_hex);
    void fail(const QString& reason);
    void finish();
    void emitOverall(qint64 current_bytes);  // + the bytes held of the file in progress

    Link& link_;
    Phase phase_ = Phase::Idle;
    Goal goal_ = Goal::List;
    QString directory_;
    QStringList wanted_, chosen_;
    bool cancelled_ = false;
    bool sending_ = false;                   // inside our own link_.send(): the sent line is ours
    bool synced_ = false;                    // the sync PONG has arrived
    std::deque<bool> outstanding_;           // per line sent since the sync PING: is it ours?
    std::vector<RemoteLog> listing_, logs_;  // being received / the last complete list
    QString list_error_;                     // the first malformed LOGFILE line, if any
    std::vector<RemoteFile> files_;          // the chosen logs' files, each main file first
    std::size_t current_ = 0;
    qint64 done_bytes_ = 0, total_bytes_ = 0;  // of the files before current_ / of all
    QStringList finished_paths_;
    std::unique_ptr<QFile> file_;  // the local file being written
};

}  // namespace kestrel::station
