// RoutePlannerFeed: a confirmed map click flies around mapped obstacles (RLLC.md §5.2.1) instead of
// a straight GOTO through them. The station asks the daemon to plan first, and flies a detour only
// after the pilot confirmed it:
//
//   planTo(x, y, z)            PLAN x y z   (any session; moves nothing)
//   OK PLAN id=N straight=yes  FOLLOW N at once: the straight line, what GOTO flew
//   OK PLAN id=N straight=no   nothing flies: route N shows on the map (dashed) and in the 3D view
//                              (routeChanged()), and the confirmation bar asks "Route around
//                              obstacles: n legs, L m — [Fly route] [Cancel]": Fly route sends
//                              FOLLOW N, Cancel removes the route (nothing is sent: a proposal
//                              that is not followed only goes stale)
//   ERR state … / ERR range …  nothing flies, nothing is shown; MainWindow shows the refusal and
//                              its reason like any other (status bar, message log)
//   ERR unknown / unsupported  a daemon that does not plan: GOTO x y z instead, and every later
//                              planTo() of this connection is a plain GOTO (notice() says so once;
//                              isOldDaemonRefusal() lets MainWindow leave that refusal unshown)
//
// Only the pilot flies (§4.1): for an observer's own PLAN the bar shows the route with Fly route
// disabled and a tooltip saying why, and straight=yes sends no FOLLOW either. A PLAN typed in the
// console is this station's too: its route is offered in the bar (straight or not), never flown
// without the confirmation.
//
// ROUTE lines (PLAN's answer, and the map stream: one route may come twice) are kept by id, and a
// state never goes back (proposed → flying → done | abandoned | cancelled):
//   proposed   shown (dashed) unless a route flies or this station's own proposal is offered; a
//              route another session proposed never brings up the bar
//   flying     shown solid, whoever's it is; closes the bar if it was for that route
//   done, cancelled  removed if shown (and the bar closed if it was for it)
//   abandoned  shown in the warning colour for `abandoned_show`, or until another route replaces it
// A new connection forgets every route, the bar and the fallback.
//
// Units: metres, world frame (RLLC TEL x y z). GUI thread only.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>

#include "kestrel/protocol/route_line.h"
#include "kestrel/station/link/link.h"
#include "kestrel/widgets/route.h"

namespace kestrel::widgets {
class MapView;
class RouteConfirmBar;
}  // namespace kestrel::widgets

namespace kestrel::station {

class CommandSender;

class RoutePlannerFeed : public QObject {
    Q_OBJECT
  public:
    static constexpr std::size_t kKeptRoutes = 64;  // the newest ids kept (older ones forgotten)

    RoutePlannerFeed(Link& link, CommandSender& sender, widgets::MapView& map,
                     widgets::RouteConfirmBar& bar,
                     std::chrono::milliseconds abandoned_show = std::chrono::seconds(5),
                     QObject* parent = nullptr);

    // An ERR reply to PLAN that means the daemon has no PLAN (an older kestrel-onboard).
    static bool isOldDaemonRefusal(const QString& command, const QString& code);

    bool plansRoutes() const { return !fallback_; }  // false after an old daemon's answer
    std::optional<std::uint64_t> shownRoute() const { return shown_; }
    std::optional<std::uint64_t> offeredRoute() const { return offered_; }
    void retranslateUi() { updateBlock(); }  // the bar's "only the pilot" tooltip

  public slots:
    void planTo(double x_m, double y_m, double z_m);
    void confirm();  // Fly route: FOLLOW the offered route (pilot only)
    void cancel();   // Cancel: forget the offer, remove its route

  signals:
    // The route to draw in other views (the 3D view); nullopt: none.
    void routeChanged(const std::optional<kestrel::widgets::Route>& route);
    // Something the operator should know that is no refusal (the old-daemon fallback).
    void notice(const QString& text);

  private:
    struct OwnPlan {
        QString line;
        double x = 0, y = 0, z = 0;
    };
    void onStatus(const LinkStatus& status);
    void onRole(rllc::Role role);
    void onRoute(const rllc::RouteLine& route);
    void onAccepted(const QString& command, const QString& reply);
    void onRefused(const QString& command, const QString& code, const QString& reason);
    std::optional<OwnPlan> takeOwn(const QString& command);
    void offer(std::uint64_t id, int legs, double length_m, bool around);
    void closeOffer();
    void show(std::uint64_t id);
    void hide();
    void updateBlock();
    bool pilot() const { return role_ == rllc::Role::Pilot; }

    Link& link_;
    CommandSender& sender_;
    widgets::MapView& map_;
    widgets::RouteConfirmBar& bar_;
    std::optional<rllc::Role> role_;
    bool connected_ = false;
    bool fallback_ = false;    // the daemon answered PLAN with ERR unknown
    std::deque<OwnPlan> own_;  // planTo()'s PLANs waiting for their reply
    std::map<std::uint64_t, rllc::RouteLine> routes_;
    std::optional<std::uint64_t> shown_;    // on the map and in routeChanged()
    std::optional<std::uint64_t> offered_;  // in the confirmation bar
    QTimer abandoned_timer_;                // single shot: removes a shown abandoned route
};

// A ROUTE line as the views draw it (done and cancelled routes are not drawn: Proposed style).
widgets::Route toDisplay(const rllc::RouteLine& route);

}  // namespace kestrel::station
