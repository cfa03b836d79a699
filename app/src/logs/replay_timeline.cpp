#include "kestrel/station/logs/replay_timeline.h"

#include <algorithm>
#include <map>

namespace kestrel::station {
namespace {

bool isOut(const protocol::blackbox::RllcRecord& r) {
    return r.direction == "out";
}

std::optional<rllc::Role> roleOf(const std::string& line) {
    if (line == "OK pilot") return rllc::Role::Pilot;
    if (line == "OK observer") return rllc::Role::Observer;
    return std::nullopt;
}

}  // namespace

std::vector<ReplaySession> ReplayTimeline::sessions(
    const std::vector<protocol::blackbox::RllcRecord>& rllc) {
    std::map<std::int64_t, ReplaySession> by_id;
    for (const auto& r : rllc) {
        if (!isOut(r)) continue;
        auto [it, first] = by_id.try_emplace(r.session);
        ReplaySession& s = it->second;
        if (first) s.id = r.session, s.first_t = r.t;
        ++s.lines_out;
        s.first_t = std::min(s.first_t, r.t);
        s.last_t = std::max(s.last_t, r.t);
        if (!s.role) s.role = roleOf(r.line);
    }
    std::vector<ReplaySession> out;
    for (auto& [id, s] : by_id)
        out.push_back(s);
    return out;
}

ReplayTimeline ReplayTimeline::fromRecords(const std::vector<protocol::blackbox::RllcRecord>& rllc,
                                           std::int64_t session) {
    ReplayTimeline tl;
    double last = -1e300;
    for (const auto& r : rllc) {
        if (r.session != session || !isOut(r)) continue;
        last = std::max(last, r.t);
        if (r.line.rfind("MSG ", 0) == 0) tl.messages_.push_back(tl.lines_.size());
        if (!tl.role_) tl.role_ = roleOf(r.line);
        tl.lines_.push_back({last, r.line});
    }
    return tl;
}

ReplayTimeline ReplayTimeline::fromLines(std::vector<Line> lines) {
    ReplayTimeline tl;
    tl.lines_ = std::move(lines);
    double last = -1e300;
    for (std::size_t i = 0; i < tl.lines_.size(); ++i) {
        Line& l = tl.lines_[i];
        last = std::max(last, l.t);
        l.t = last;
        if (l.text.rfind("MSG ", 0) == 0) tl.messages_.push_back(i);
    }
    return tl;
}

std::size_t ReplayTimeline::upperBound(double t) const {
    const auto it = std::upper_bound(lines_.begin(), lines_.end(), t,
                                     [](double v, const Line& l) { return v < l.t; });
    return static_cast<std::size_t>(it - lines_.begin());
}

double ReplayClock::setSpeed(double speed) {
    if (!(speed == speed)) speed = 1.0;  // NaN
    speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
    return speed_;
}

double ReplayClock::seek(double t) {
    if (!(t == t)) t = start_;
    t_ = std::clamp(t, start_, end_);
    if (atEnd()) playing_ = false;
    return t_;
}

double ReplayClock::advance(double wall_s) {
    if (!playing_ || !(wall_s > 0)) return t_;
    t_ = std::min(end_, t_ + wall_s * speed_);
    if (atEnd()) playing_ = false;
    return t_;
}

}  // namespace kestrel::station
