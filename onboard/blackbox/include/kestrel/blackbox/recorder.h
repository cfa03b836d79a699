// The black-box recorder: every sensor frame and every decision of a flight into one crash-safe
// log per flight (format: protocol/BLACKBOX.md), written off the control thread.
//
// Contract:
//  - One log per flight (BLACKBOX.md §1.1): the control thread calls observe(t, in_flight) every
//    cycle; FlightSegmenter decides the cuts. The first log opens at construction; a log closes
//    post_landing_s after a landing (and the next flight's log opens, so its pre-flight ground
//    time is the start of that flight's log), or after max_ground_s on the ground without a
//    take-off (a ground log; only the newest keep_ground_logs of them are kept). Without
//    observe() calls the recorder writes one log, as before. Each log has its own header
//    (log_index = its number in this run), t = s since ITS start, its own end marker, and
//    `event` rows of kind `flight` (takeoff, landing, log_end). The writer thread closes the old
//    log and creates the next one: the control thread never waits for a file. observe() also
//    keeps each log's LogFacts (take-offs, first take-off, time airborne, length; log_store.h),
//    which active() hands to LogStore for LOG list (RLLC.md §5.8).
//  - record*() never block on the disk: they take a mutex for a queue push (no I/O, no waiting
//    on the writer) and return. The queue is bounded by bytes (RecorderConfig::queue_bytes); when
//    it is full the oldest SENSOR records (lidar, imu, sonar, baro, dose, truth, raw) are dropped
//    first, then the oldest others; drops are counted (stats()) and noted in the log as "blackbox"
//    events.
//  - A writer thread commits one transaction every commit_period_s (≤ 0.1 s): on kill -9 or power
//    loss (SyncMode::Full) at most the last period plus the commit in flight is lost (≤ 200 ms).
//  - Disk full, a write error, or a log that cannot be created: on_error is called ONCE with a
//    precise message (the daemon turns it into a Fatal MSG), recording stops cleanly (what was
//    committed stays readable), record*() become no-ops, the flight goes on.
//  - Times: `t` of the Record overload is seconds since the current log's start (flightTime() on
//    the thread that calls observe(), so that a cut cannot fall between the two); the sample
//    overloads take the samples' injected-clock time and subtract the log's start (clock.now()
//    when it opened); rllc/message/event stamp clock.now() against the log they go into.
//  - One file per finished log (BLACKBOX.md §1.3): while a log is recorded it is NAME.kbb + its
//    NAME.kbb-wal (crash-safe at every byte); once it is closed cleanly — at a cut or at stop() —
//    a finisher thread makes it one self-contained NAME.kbb (format::finishLog: a checkpointed
//    copy replaces the header, then the -wal goes), off the writer thread so that the next log's
//    commits keep their 100 ms period. stop() returns after the last log is finished.
//  - Crash repair: at construction, every kestrel-*.kbb in the folder that still has its -wal
//    (a log a killed or crashed daemon left) is handed to the finisher too and made one file with
//    every complete transaction; what was recovered (records per stream, up to which t) is
//    written into the new log as an event `blackbox repaired` (or `repair_failed` with the
//    reason; the files are then left as they are) and kept in finishReports(). A pair that
//    another process has open (being recorded) is left alone.
//  - Surplus ground logs are deleted by the finisher, after their own finish.
// Threads: record*() and stats() from any thread; construct/stop()/destroy from one thread.
// on_error runs on the writer thread (or inside the constructor when the log cannot be created).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/blackbox/flight_segmenter.h"
#include "kestrel/blackbox/log_store.h"
#include "kestrel/onboard/clock.h"
#include "kestrel/protocol/blackbox/log_finish.h"
#include "kestrel/protocol/blackbox/log_writer.h"
#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::blackbox {

namespace format = protocol::blackbox;

struct RecorderConfig {
    // Folder of the logs (kestrel-onboard --blackbox DIR); created if missing. One log per flight,
    // named by its start time (UTC): DIR/kestrel-YYYYMMDD-HHMMSS.kbb (+ "-2", "-3"... when taken).
    // Only logs this recorder wrote are ever deleted (surplus ground logs, keep_ground_logs).
    // Empty = format::defaultLogDirectory($HOME) = $HOME/.local/share/kestrel/blackbox.
    std::string directory;
    std::size_t queue_bytes = 32u << 20;  // bytes; ≈ 2 min of 40 Hz scans if the disk stalls
    double commit_period_s = 0.1;         // s, in (0, 0.1]
    format::WriterOptions writer;         // SyncMode::Full by default
    FlightSegmenterConfig segmenter;      // post_landing_s (10 s), max_ground_s (600 s)
    std::size_t keep_ground_logs = 1;     // ground logs (no take-off) of this run kept, newest
};

struct RecorderStats {
    std::uint64_t recorded = 0;        // records accepted by record*()
    std::uint64_t written = 0;         // records committed to the log
    std::uint64_t dropped_sensor = 0;  // sensor records dropped because the queue was full
    std::uint64_t dropped_other = 0;   // other records dropped (queue full of non-sensor records)
    std::uint64_t ignored = 0;         // records offered after recording stopped
    std::size_t queued_bytes = 0;
    std::uint64_t transactions = 0;
    std::int64_t logs = 0;  // logs opened (the current one included)
    bool recording = false;
};

class Recorder {
  public:
    using ErrorCallback = std::function<void(const std::string& message)>;

    // Creates the first log and starts the writer thread. header.start_unix / start_wall_time
    // are filled from the system clock when left empty (they name the file); later logs take
    // the system clock at their cut. header.log_index is set per log (1, 2, ...).
    Recorder(RecorderConfig config, format::FlightHeader header, const onboard::Clock& clock,
             ErrorCallback on_error);
    ~Recorder();  // stop()
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // Writes what is queued, the end marker, and closes the log. Idempotent.
    void stop();

    // The vehicle's state at injected-clock time t (s, non-decreasing): in_flight = the motors
    // are armed or the flight state is not `landed`. From the control thread, once per cycle,
    // before that cycle's records. True when it cut: the records after it go to the next log
    // (state trackers that write a log's initial values, ChangeTracker, start again).
    bool observe(double t, bool in_flight);

    bool recording() const { return recording_.load(std::memory_order_acquire); }
    // The log being written ("" if it could not be created). Changes at a cut, once the writer
    // thread has opened the next log (≤ commit_period_s after observe() cut).
    std::string path() const;
    // For LogStore: path() with its committedWalBytes(), read together (path "" when not
    // recording: stopped, or after an error), and the LogFacts of every log of this run still
    // on disk (surplus ground logs leave the list when deleted), oldest first. The facts come
    // from observe() (the FlightSegmenter's take-offs and landings, time in flight) and the
    // headers this recorder wrote; the open log's duration_s is clock.now() - startTime().
    // Always a value (std::optional for LogStore's callback type).
    std::optional<ActiveLog> active() const;
    // The log folder (RecorderConfig::directory, the default filled in), even if it is unusable.
    const std::string& directory() const { return config_.directory; }
    // s, injected clock at the current log's start (for the records queued from now on).
    double startTime() const { return t0_.load(std::memory_order_acquire); }
    // s since the current log's start for an injected-clock time: the t of the Record overload.
    double flightTime(double clock_t) const { return clock_t - startTime(); }
    RecorderStats stats() const;
    // What the finisher did so far, in order: every finished log of this run and every crash
    // pair it repaired (or refused to). Complete for this run once stop() has returned.
    std::vector<format::FinishReport> finishReports() const;
    // Length in bytes of the log's -wal file up to the end of its last committed transaction
    // (0 if the log could not be created). Those bytes never change again: the WAL is only
    // appended to, never checkpointed (BLACKBOX.md §1) — so a download of the log being recorded
    // can take this prefix and verify it (log_store.h). Updated after every commit.
    std::uint64_t committedWalBytes() const {
        return committed_wal_bytes_.load(std::memory_order_acquire);
    }

    // A record whose t is already seconds since the flight's start.
    void record(format::Record r);

    // Sensor samples (t = injected-clock time; converted to flight time).
    void record(const sensors::SensorFrame& frame);
    void record(const sensors::ImuSample& s);
    void record(const sensors::LidarScan& s);
    void record(const sensors::SonarSample& s);
    void record(const sensors::BaroSample& s);
    void record(const sensors::DoseSample& s);
    void record(const sensors::VehicleCommand& c);

    // Stamped with clock.now().
    void rllc(std::int64_t session, bool outgoing, std::string line);
    void message(rllc::Level level, std::string source, std::string text);
    void event(std::string kind, std::string name, std::string detail);

  private:
    struct Queued {
        std::uint64_t seq;
        format::Record record;
    };
    // A cut between two logs: the records from seq `first_seq` on go to the next log.
    struct CutRequest {
        std::uint64_t first_seq;
        double end_t;     // s, the old log's end (its flight time at the cut)
        bool ground_log;  // the old log had no take-off (a ground log: may be deleted later)
        format::FlightHeader header;  // the next log's
    };
    // Work for the finisher thread (one at a time, in the order queued).
    struct FinishJob {
        enum class Kind { Finish, Repair, Delete } kind;
        std::string path;  // the log's main file
    };
    void run();
    void finisherRun();
    void queueFinish(FinishJob job);          // any thread
    void deleteLog(const std::string& path);  // finisher thread
    void fail(const std::string& message);
    void noteCommitted();  // after a commit: committed_wal_bytes_ = the -wal file's size
    // Writer thread: closes the current log and opens the next. False + lastError on failure.
    bool cutOver(const CutRequest& cut, std::string* error);
    void queue(format::Record r);         // under mutex_
    void queueStamped(format::Record r);  // under mutex_: t = clock.now() - t0

    RecorderConfig config_;
    const onboard::Clock& clock_;
    ErrorCallback on_error_;
    std::atomic<double> t0_{0};
    std::string path_;  // under mutex_ (written by the writer thread at a cut)
    std::unique_ptr<format::LogWriter> writer_;  // used by the writer thread only
    format::FlightHeader header_;                // the first log's, template for the next
    FlightSegmenter segmenter_;                  // control thread only (observe)
    double last_t_ = 0;                          // control thread: the previous observe()'s t
    bool last_in_flight_ = false;                // control thread: its in_flight
    std::deque<std::string> ground_logs_;        // writer thread: closed ground logs, oldest first
    std::uint64_t written_before_ = 0;           // writer thread: records of the closed logs
    std::uint64_t transactions_before_ = 0;      // writer thread

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Queued> sensors_, others_;
    std::deque<CutRequest> cuts_;  // in seq order
    std::size_t queued_bytes_ = 0;
    std::uint64_t seq_ = 0;
    bool stop_requested_ = false;
    RecorderStats stats_;  // under mutex_ (recording and written are updated by the writer)
    // Under mutex_: this run's logs, oldest first; back() is the one records go into now (its
    // name is filled in by the writer thread when it created the file).
    std::vector<LogFacts> facts_;

    std::shared_ptr<const std::string> main_bytes_;  // under mutex_: path_'s main file (active())

    mutable std::mutex finish_mutex_;
    std::condition_variable finish_wake_;
    std::deque<FinishJob> finish_jobs_;                 // under finish_mutex_
    bool finish_stop_ = false;                          // under finish_mutex_: drain, then end
    std::vector<format::FinishReport> finish_reports_;  // under finish_mutex_
    std::thread finisher_;

    std::atomic<bool> recording_{false};
    std::atomic<std::uint64_t> committed_wal_bytes_{0};
    std::thread thread_;
};

}  // namespace kestrel::blackbox
