#include "kestrel/station/link/replay_link.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <set>

#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/message.h"

namespace kestrel::station {

ReplayLink::ReplayLink(QObject* parent) : Link(parent) {
    timer_.setInterval(20);  // 50 Hz: finer than TEL's 25 Hz at 1×
    connect(&timer_, &QTimer::timeout, this, &ReplayLink::tick);
}

ReplayLink::~ReplayLink() = default;

bool ReplayLink::load(const QString& path, std::optional<qint64> session, QString* error) {
    namespace bb = protocol::blackbox;
    std::string why;
    auto log = bb::LogReader::open(path.toStdString(), &why);
    if (!log) {
        if (error) *error = QString::fromStdString(why);
        return false;
    }
    std::vector<bb::RllcRecord> rllc;
    log->forEach<bb::RllcRecord>([&](const bb::RllcRecord& r) { rllc.push_back(r); });
    auto sessions = ReplayTimeline::sessions(rllc);
    std::optional<std::int64_t> pick;
    if (session && *session == kStreamsSession) {
        // Asked for the streams: a session that ended early (the link lost) shows only its part.
    } else if (session) {
        for (const auto& s : sessions)
            if (s.id == *session) pick = s.id;
        if (!pick) {
            if (error) *error = tr("the log holds no session %1").arg(*session);
            return false;
        }
    } else {
        // A session that received no TEL is no station's view of the flight (a script, a log
        // download): the recorded streams show more of it.
        std::set<std::int64_t> with_tel;
        for (const auto& r : rllc)
            if (r.direction == "out" && r.line.rfind("TEL ", 0) == 0) with_tel.insert(r.session);
        std::vector<ReplaySession> watched;
        for (const auto& s : sessions)
            if (with_tel.count(s.id)) watched.push_back(s);
        for (const auto& s : watched)
            if (!pick && s.role == rllc::Role::Pilot) pick = s.id;
        if (!pick && !watched.empty()) {
            pick = std::max_element(watched.begin(), watched.end(),
                                    [](const ReplaySession& a, const ReplaySession& b) {
                                        return a.lines_out < b.lines_out;
                                    })
                       ->id;
        }
    }
    ReplayTimeline timeline;
    ReplayLines made;
    if (pick) {
        timeline = ReplayTimeline::fromRecords(rllc, *pick);
    } else {
        made = synthesiseReplayLines(readReplayStreams(*log));
        if (made.lines.empty()) {
            if (error)
                *error = tr("the log holds neither an RLLC session nor flight data to replay");
            return false;
        }
        timeline = ReplayTimeline::fromLines(std::move(made.lines));
        made.lines.clear();
    }
    close();
    source_ = pick ? Source::Session : Source::Streams;
    sessions_ = std::move(sessions);
    session_ = pick.value_or(0);
    synthesised_ = std::move(made);
    timeline_ = std::move(timeline);
    name_ = QFileInfo(path).fileName();
    start_unix_ = log->header().start_unix;
    clock_ = ReplayClock(timeline_.start(), timeline_.end());
    next_ = 0;
    setState(LinkStatus::State::Disconnected);  // now a replay: status().replay is set
    return true;
}

void ReplayLink::open(const Endpoint&) {
    next_ = 0;
    clock_.seek(timeline_.start());
    setState(LinkStatus::State::Connected);
    feedUpTo(timeline_.upperBound(clock_.position()));
    emit positionChanged(clock_.position());
}

void ReplayLink::close() {
    pause();
    if (status_.state != LinkStatus::State::Disconnected) setState(LinkStatus::State::Disconnected);
}

bool ReplayLink::send(const QString&) {
    ++send_attempts_;
    return false;
}

QDateTime ReplayLink::lineTime() const {
    const auto ms = static_cast<qint64>(std::llround((start_unix_ + line_t_) * 1000.0));
    // Without a start the flight time itself: shown as hh:mm:ss.zzz from 00:00:00.
    return start_unix_ > 0 ? QDateTime::fromMSecsSinceEpoch(ms)
                           : QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC);
}

void ReplayLink::play() {
    if (status_.state != LinkStatus::State::Connected) open();
    clock_.play();
    if (clock_.playing()) {
        wall_.start();
        timer_.start();
    }
}

void ReplayLink::pause() {
    clock_.pause();
    timer_.stop();
}

double ReplayLink::setSpeed(double speed) {
    return clock_.setSpeed(speed);
}

void ReplayLink::seek(double t) {
    if (status_.state != LinkStatus::State::Connected) open();
    const double before = clock_.position();
    const double at = clock_.seek(t);
    if (at < before) {
        // Backwards: derived state (trail, map) is rebuilt from the start, as after a reconnect.
        setState(LinkStatus::State::Disconnected);
        setState(LinkStatus::State::Connected);
        next_ = 0;
    }
    feedUpTo(timeline_.upperBound(at));
    emit positionChanged(at);
}

void ReplayLink::step() {
    pause();
    if (status_.state != LinkStatus::State::Connected) open();
    if (next_ >= timeline_.size()) return;
    clock_.seek(timeline_.at(next_).t);
    feedUpTo(next_ + 1);
    emit positionChanged(clock_.position());
}

bool ReplayLink::jumpToMessage(std::size_t k) {
    if (k >= timeline_.messages().size()) return false;
    seek(timeline_.at(timeline_.messages()[k]).t);
    return true;
}

void ReplayLink::tick() {
    const double wall_s = static_cast<double>(wall_.restart()) / 1000.0;
    const double t = clock_.advance(wall_s);
    feedUpTo(timeline_.upperBound(t));
    emit positionChanged(t);
    if (!clock_.playing()) timer_.stop();
}

void ReplayLink::feedUpTo(std::size_t end) {
    end = std::min(end, timeline_.size());
    while (next_ < end && status_.state == LinkStatus::State::Connected) {
        const ReplayTimeline::Line& line = timeline_.at(next_++);
        line_t_ = line.t;
        emitLine(line.text);
    }
}

// What TcpLink does with a line of an authenticated session (Link::emitStream).
void ReplayLink::emitLine(const std::string& line) {
    emit lineReceived(QString::fromStdString(line));
    const rllc::ParseResult parsed = rllc::parseLine(line);
    if (!parsed.ok()) {
        emit problem(
            tr("malformed line in the log: %1").arg(QString::fromStdString(parsed.error.text)));
        return;
    }
    const rllc::Message& m = *parsed.message;
    if (const auto error = emitStream(m)) {
        emit problem(tr("bad %1 in the log: %2")
                         .arg(QString::fromStdString(m.verb), QString::fromStdString(*error)));
    }
}

void ReplayLink::setState(LinkStatus::State state) {
    status_ = {};
    status_.state = state;
    status_.replay = name_;
    if (state == LinkStatus::State::Connected) {
        status_.role = timeline_.role();
    }
    emit statusChanged(status_);
    if (state == LinkStatus::State::Connected && status_.role) emit roleChanged(*status_.role);
}

}  // namespace kestrel::station
