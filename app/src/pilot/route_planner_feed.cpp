#include "kestrel/station/pilot/route_planner_feed.h"

#include <QRegularExpression>

#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/link/rllc_commands.h"
#include "kestrel/widgets/map_view.h"
#include "kestrel/widgets/route_confirm_bar.h"

namespace kestrel::station {

namespace {

// proposed < flying < every end state: a line that would go back is a late duplicate.
int stage(rllc::RouteState s) {
    switch (s) {
        case rllc::RouteState::Proposed:
            return 0;
        case rllc::RouteState::Flying:
            return 1;
        case rllc::RouteState::Done:
        case rllc::RouteState::Abandoned:
        case rllc::RouteState::Cancelled:
            return 2;
    }
    return 0;
}

bool ended(rllc::RouteState s) {
    return stage(s) == 2;
}

}  // namespace

widgets::Route toDisplay(const rllc::RouteLine& route) {
    widgets::Route out;
    out.id = route.id;
    out.length_m = route.length_m;
    out.points = route.points;
    if (route.state == rllc::RouteState::Flying) out.style = widgets::Route::Style::Flying;
    if (route.state == rllc::RouteState::Abandoned) out.style = widgets::Route::Style::Abandoned;
    return out;
}

bool RoutePlannerFeed::isOldDaemonRefusal(const QString& command, const QString& code) {
    return verbOf(command) == QLatin1String("PLAN") &&
           (code == QLatin1String("unknown") || code == QLatin1String("unsupported"));
}

RoutePlannerFeed::RoutePlannerFeed(Link& link, CommandSender& sender, widgets::MapView& map,
                                   widgets::RouteConfirmBar& bar,
                                   std::chrono::milliseconds abandoned_show, QObject* parent)
    : QObject(parent), link_(link), sender_(sender), map_(map), bar_(bar) {
    abandoned_timer_.setSingleShot(true);
    abandoned_timer_.setInterval(static_cast<int>(abandoned_show.count()));
    connect(&abandoned_timer_, &QTimer::timeout, this, &RoutePlannerFeed::hide);
    connect(&link_, &Link::statusChanged, this, &RoutePlannerFeed::onStatus);
    connect(&link_, &Link::roleChanged, this, &RoutePlannerFeed::onRole);
    connect(&link_, &Link::routeReceived, this, &RoutePlannerFeed::onRoute);
    connect(&sender_, &CommandSender::accepted, this, &RoutePlannerFeed::onAccepted);
    connect(&sender_, &CommandSender::refused, this, &RoutePlannerFeed::onRefused);
    connect(&bar_, &widgets::RouteConfirmBar::flyRequested, this, &RoutePlannerFeed::confirm);
    connect(&bar_, &widgets::RouteConfirmBar::cancelRequested, this, &RoutePlannerFeed::cancel);
    onStatus(link_.status());
}

void RoutePlannerFeed::onStatus(const LinkStatus& status) {
    const bool connected = status.state == LinkStatus::State::Connected;
    if (connected && !connected_) {
        // A (re)connection may be to another daemon, or another run: nothing carries over.
        fallback_ = false;
        routes_.clear();
    }
    if (!connected) {
        own_.clear();
        closeOffer();
        hide();
    }
    connected_ = connected;
    role_ = connected ? status.role : std::nullopt;
    updateBlock();
}

void RoutePlannerFeed::onRole(rllc::Role role) {
    role_ = role;
    updateBlock();
}

void RoutePlannerFeed::updateBlock() {
    bar_.setFlyBlocked(pilot() ? QString()
                               : tr("Only the pilot can fly a route: take the pilot seat first "
                                    "(Vehicle menu)"));
}

void RoutePlannerFeed::planTo(double x_m, double y_m, double z_m) {
    if (fallback_) {
        sender_.send(commands::goTo(x_m, y_m, z_m));
        return;
    }
    // A new PLAN replaces the proposal offered before (the daemon cancels it).
    closeOffer();
    if (shown_ && routes_.count(*shown_) && routes_.at(*shown_).state == rllc::RouteState::Proposed)
        hide();
    const QString line = commands::plan(x_m, y_m, z_m);
    // Queued first: a reply may arrive before send() returns (a test double answers at once).
    own_.push_back({line, x_m, y_m, z_m});
    if (!sender_.send(line)) own_.pop_back();
}

std::optional<RoutePlannerFeed::OwnPlan> RoutePlannerFeed::takeOwn(const QString& command) {
    // Replies come in order (command_sender.h): ours is the oldest of ours, if it is this line.
    if (own_.empty() || own_.front().line != command) return std::nullopt;
    OwnPlan p = own_.front();
    own_.pop_front();
    return p;
}

void RoutePlannerFeed::onAccepted(const QString& command, const QString& reply) {
    if (verbOf(command) != QLatin1String("PLAN")) return;
    const std::optional<OwnPlan> own = takeOwn(command);
    static const QRegularExpression re(
        QStringLiteral("^OK PLAN id=(\\d+) straight=(yes|no) legs=(\\d+) length=([0-9.eE+-]+)"));
    const auto m = re.match(reply);
    if (!m.hasMatch()) return;
    const std::uint64_t id = m.captured(1).toULongLong();
    const bool straight = m.captured(2) == QLatin1String("yes");
    if (own && straight && pilot()) {
        sender_.send(commands::follow(id));  // the straight line: what GOTO flew
        return;
    }
    offer(id, m.captured(3).toInt(), m.captured(4).toDouble(), !straight);
}

void RoutePlannerFeed::onRefused(const QString& command, const QString& code,
                                 const QString& /*reason*/) {
    const QString verb = verbOf(command);
    if (verb == QLatin1String("FOLLOW")) {
        // A stale or replaced proposal: it will not fly, so it is not left on the map.
        const std::uint64_t id = command.section(QLatin1Char(' '), 1, 1).toULongLong();
        if (shown_ == id && routes_.count(id) && routes_.at(id).state == rllc::RouteState::Proposed)
            hide();
        return;
    }
    if (verb != QLatin1String("PLAN")) return;
    const std::optional<OwnPlan> own = takeOwn(command);
    if (!isOldDaemonRefusal(command, code)) return;  // MainWindow shows why
    if (!fallback_) {
        fallback_ = true;
        emit notice(
            tr("This vehicle does not plan routes around obstacles (an older "
               "kestrel-onboard): map clicks fly the straight line (GOTO)"));
    }
    if (own) sender_.send(commands::goTo(own->x, own->y, own->z));
}

void RoutePlannerFeed::offer(std::uint64_t id, int legs, double length_m, bool around) {
    offered_ = id;
    if (routes_.count(id) && !ended(routes_.at(id).state)) show(id);
    updateBlock();
    bar_.propose(legs, length_m, around);
}

void RoutePlannerFeed::closeOffer() {
    offered_.reset();
    bar_.clear();
}

void RoutePlannerFeed::confirm() {
    if (!offered_ || !pilot()) return;
    const std::uint64_t id = *offered_;
    closeOffer();
    sender_.send(commands::follow(id));
}

void RoutePlannerFeed::cancel() {
    if (!offered_) return;
    const std::uint64_t id = *offered_;
    closeOffer();
    if (shown_ == id) hide();
}

void RoutePlannerFeed::onRoute(const rllc::RouteLine& route) {
    if (const auto it = routes_.find(route.id); it != routes_.end()) {
        // The same line again (PLAN's answer and the map stream), or a late copy of an earlier
        // state, or a second end: nothing new.
        if (route.state == it->second.state || stage(route.state) < stage(it->second.state) ||
            ended(it->second.state))
            return;
    }
    routes_[route.id] = route;
    while (routes_.size() > kKeptRoutes)
        routes_.erase(routes_.begin());

    const bool is_shown = shown_ == route.id;
    switch (route.state) {
        case rllc::RouteState::Proposed: {
            const bool flying = shown_ && routes_.count(*shown_) &&
                                routes_.at(*shown_).state == rllc::RouteState::Flying;
            // Ours is shown once its OK PLAN names it (offer()); another proposal only when
            // nothing of ours or in flight is shown.
            if (!flying && !offered_ && own_.empty()) show(route.id);
            break;
        }
        case rllc::RouteState::Flying:
            if (offered_ == route.id) closeOffer();
            show(route.id);
            break;
        case rllc::RouteState::Abandoned:
            if (offered_ == route.id) closeOffer();
            show(route.id);
            abandoned_timer_.start();
            break;
        case rllc::RouteState::Done:
        case rllc::RouteState::Cancelled:
            if (offered_ == route.id) closeOffer();
            if (is_shown) hide();
            break;
    }
}

void RoutePlannerFeed::show(std::uint64_t id) {
    const auto it = routes_.find(id);
    if (it == routes_.end()) return;
    if (it->second.state != rllc::RouteState::Abandoned) abandoned_timer_.stop();
    shown_ = id;
    const widgets::Route r = toDisplay(it->second);
    map_.setRoute(r);
    emit routeChanged(r);
}

void RoutePlannerFeed::hide() {
    abandoned_timer_.stop();
    if (!shown_) return;
    shown_.reset();
    map_.setRoute(std::nullopt);
    emit routeChanged(std::nullopt);
}

}  // namespace kestrel::station
