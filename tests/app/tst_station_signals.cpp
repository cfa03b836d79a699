// Issue 21 §5: the station's simulator child dies with the station. The real kestrel-station
// --sim (offscreen, its gamepad on as an operator has it) is started as a process; once its
// kestrel-onboard child listens:
//   - SIGTERM, or SIGINT, to the station: it exits with status 0 within a few seconds, and the
//     child is gone (the station's normal shutdown stopped it);
//   - SIGKILL to the station: the child ends by itself. The design bound is "within a second"
//     (PR_SET_PDEATHSIG: SIGTERM the moment the station dies, then the daemon's own clean
//     shutdown); asserted here with room for a loaded machine (5 s), the time measured printed.
// Either way the child's black box (recorded under the test's own HOME) ends cleanly.
// Linux only (/proc). Loopback only: the station's child listens on 127.0.0.1:0.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <sys/types.h>
#include <unistd.h>

#include <csignal>
#include <memory>
#include <string>
#include "kestrel/protocol/blackbox/log_reader.h"

namespace {

// The processes whose parent is `pid` (every thread's children).
QList<pid_t> childrenOf(pid_t pid) {
    QList<pid_t> out;
    const QDir tasks(QStringLiteral("/proc/%1/task").arg(pid));
    for (const QString& tid : tasks.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile f(tasks.filePath(tid + QStringLiteral("/children")));
        if (!f.open(QIODevice::ReadOnly)) continue;
        for (const QByteArray& word : f.readAll().simplified().split(' ')) {
            bool ok = false;
            const pid_t child = word.toInt(&ok);
            if (ok && !out.contains(child)) out << child;
        }
    }
    return out;
}

// Running: it exists and is not a zombie (an orphan that exited may wait for init to reap it).
bool running(pid_t pid) {
    QFile f(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!f.open(QIODevice::ReadOnly)) return false;
    const QByteArray stat = f.readAll();
    const qsizetype paren = stat.lastIndexOf(')');
    if (paren < 0 || paren + 2 >= stat.size()) return false;
    const char state = stat.at(paren + 2);
    return state != 'Z' && state != 'X';
}

QString exeOf(pid_t pid) {
    return QFile::symLinkTarget(QStringLiteral("/proc/%1/exe").arg(pid));
}

// The socket inodes of the TCP sockets in LISTEN state (IPv4), from /proc/net/tcp.
QStringList listeningInodes() {
    QStringList out;
    QFile f(QStringLiteral("/proc/net/tcp"));
    if (!f.open(QIODevice::ReadOnly)) return out;
    f.readLine();  // header
    while (!f.atEnd()) {
        const QList<QByteArray> cols = f.readLine().simplified().split(' ');
        if (cols.size() > 9 && cols[3] == "0A") out << QString::fromLatin1(cols[9]);
    }
    return out;
}

// Whether `pid` holds a listening TCP socket.
bool listens(pid_t pid) {
    const QStringList inodes = listeningInodes();
    const QDir fds(QStringLiteral("/proc/%1/fd").arg(pid));
    for (const QString& fd : fds.entryList(QDir::System | QDir::NoDotAndDotDot)) {
        const QString target = QFile::symLinkTarget(fds.filePath(fd));
        // symLinkTarget makes "socket:[123]" absolute: look at the file name only.
        const qsizetype at = target.lastIndexOf(QStringLiteral("socket:["));
        if (at < 0) continue;
        const QString inode = target.mid(at + 8).chopped(1);
        if (inodes.contains(inode)) return true;
    }
    return false;
}

// Waits (bounded) for `condition`; true if it held within `timeout_ms`.
template <typename F>
bool waitFor(F condition, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    while (!condition()) {
        if (t.elapsed() > timeout_ms) return false;
        QTest::qWait(20);
    }
    return true;
}

// Ends a child that a failed test left behind: no orphan from the test itself.
struct ChildGuard {
    pid_t pid = 0;
    ~ChildGuard() {
        if (pid > 0 && running(pid)) ::kill(pid, SIGKILL);
    }
};

// The one black-box log under `home` (the daemon's default directory) ended cleanly; else why not.
QString blackboxProblem(const QString& home) {
    const QDir dir(home + QStringLiteral("/.local/share/kestrel/blackbox"));
    const QStringList logs = dir.entryList({QStringLiteral("*.kbb")}, QDir::Files);
    if (logs.size() != 1)
        return QStringLiteral("%1 black-box logs in %2").arg(logs.size()).arg(dir.path());
    std::string error;
    const auto log = kestrel::protocol::blackbox::LogReader::open(
        dir.filePath(logs.front()).toStdString(), &error);
    if (!log) return QString::fromStdString(error);
    if (!log->endedCleanly()) return QString::fromStdString(log->damageReport());
    return {};
}

}  // namespace

class TestStationSignals : public QObject {
    Q_OBJECT
  private:
    std::unique_ptr<QTemporaryDir> home_;  // HOME and XDG_CONFIG_HOME: nothing of the user's

    // Starts `kestrel-station --sim`; once its kestrel-onboard child listens, its pid.
    pid_t startStation(QProcess& station) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("HOME"), home_->path());
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), home_->filePath(QStringLiteral(".config")));
        env.remove(QStringLiteral("XDG_DATA_HOME"));
        station.setProcessEnvironment(env);
        station.setProcessChannelMode(QProcess::MergedChannels);
        station.start(QStringLiteral(KESTREL_STATION_PATH), {QStringLiteral("--sim")});
        if (!station.waitForStarted(10000)) return 0;
        const pid_t station_pid = static_cast<pid_t>(station.processId());
        pid_t child = 0;
        const bool up = waitFor(
            [&] {
                if (station.state() != QProcess::Running) return true;
                if (child == 0) {
                    for (pid_t c : childrenOf(station_pid)) {
                        if (exeOf(c).endsWith(QStringLiteral("/kestrel-onboard"))) child = c;
                    }
                }
                return child != 0 && listens(child);
            },
            30000);
        if (!up || station.state() != QProcess::Running || child == 0) {
            qWarning("station output:\n%s", station.readAll().constData());
            return 0;
        }
        return child;
    }

  private slots:
    void init() {
        home_ = std::make_unique<QTemporaryDir>();
        QVERIFY(home_->isValid());
    }
    void cleanup() { home_.reset(); }

    void quitSignalEndsStationAndChild_data() {
        QTest::addColumn<int>("signal");
        QTest::newRow("SIGTERM") << int{SIGTERM};
        QTest::newRow("SIGINT") << int{SIGINT};
    }
    void quitSignalEndsStationAndChild() {
        QFETCH(int, signal);
        QProcess station;
        ChildGuard guard;
        guard.pid = startStation(station);
        QVERIFY2(guard.pid > 0, "the station's kestrel-onboard child did not come up");
        QTest::qWait(300);  // the station connected (or connecting): a real session to end

        QElapsedTimer t;
        t.start();
        QCOMPARE(::kill(static_cast<pid_t>(station.processId()), signal), 0);
        const bool exited = station.waitForFinished(10000);
        const QByteArray output = station.readAll();
        const char* name = QTest::currentDataTag();
        QVERIFY2(exited, qPrintable(QStringLiteral("the station still runs %1 ms after %2:\n%3")
                                        .arg(t.elapsed())
                                        .arg(QLatin1String(name), QString::fromLocal8Bit(output))));
        qInfo("station exited %lld ms after %s", static_cast<long long>(t.elapsed()), name);
        QCOMPARE(station.exitStatus(), QProcess::NormalExit);
        QVERIFY2(station.exitCode() == 0, output.constData());
        QVERIFY2(output.contains(QByteArray(": quitting")), output.constData());
        // The child was ended the clean way (its SIGTERM, not a SIGKILL after the grace): its
        // summary, forwarded by the station, names the signal.
        QVERIFY2(output.contains(QByteArray("kestrel-onboard: summary: ran")) &&
                     output.contains(QByteArray("(SIGTERM)")),
                 output.constData());
        // The station waited for its child: it is gone already (reaped, not a zombie).
        QVERIFY2(!running(guard.pid), "the station exited and left its kestrel-onboard running");
        const QString bb = blackboxProblem(home_->path());
        QVERIFY2(bb.isEmpty(), qPrintable(bb));
    }

    void killedStationTakesItsChildAlong() {
        QProcess station;
        ChildGuard guard;
        guard.pid = startStation(station);
        QVERIFY2(guard.pid > 0, "the station's kestrel-onboard child did not come up");

        QTest::qWait(300);  // as above: the station connected, the recording under way

        QElapsedTimer t;
        t.start();
        station.kill();  // SIGKILL: no handler, no destructor runs
        QVERIFY(station.waitForFinished(5000));
        const bool gone = waitFor([&] { return !running(guard.pid); }, 5000);
        const qint64 ms = t.elapsed();
        QVERIFY2(gone, qPrintable(QStringLiteral("kestrel-onboard (pid %1) still runs %2 ms "
                                                 "after its station was killed")
                                      .arg(guard.pid)
                                      .arg(ms)));
        qInfo("kestrel-onboard ended %lld ms after its station was killed",
              static_cast<long long>(ms));
        // It ended the clean way (its death signal is SIGTERM), not cut off.
        const QString bb = blackboxProblem(home_->path());
        QVERIFY2(bb.isEmpty(), qPrintable(bb));
    }
};

QTEST_GUILESS_MAIN(TestStationSignals)
#include "tst_station_signals.moc"
