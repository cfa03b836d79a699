// PreflightChecklist: the seed's check-list manager ("Safety: CheckList - Please wait. Testing all
// 4 registered items ... Good-to-Go"), issue 5 §7. Items are registered with a name and a check;
// TAKEOFF is refused until every item passes (the caller asks firstFailure()).
//
// Operator messages (update()), source "Safety" in the daemon:
//   first call                  Info    "CheckList - Please wait. Testing all N registered items"
//   every item passes           Info    "CheckList - <item>: ok[ (<detail>)]" for each item, then
//                               Info    "CheckList - Good-to-Go"
//   not passing after `grace_s` Warning "CheckList - Not Good-to-Go: <item>: <why>; ..." (once per
//                                       change of the failing set)
//   Good-to-Go lost             Warning the same "Not Good-to-Go" line
// Time: update()'s t (s, injected). Checks are called on the caller's thread; not thread-safe.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/control/flight_stack.h"

namespace kestrel::safety {

class PreflightChecklist {
  public:
    // nullopt = healthy; else why not, e.g. "no data for 1.2 s".
    using Check = std::function<std::optional<std::string>()>;
    struct Result {
        std::string name;
        std::optional<std::string> failure;
    };

    explicit PreflightChecklist(double grace_s = 2.0) : grace_s_(grace_s) {}

    void add(std::string name, Check check);
    // What stands behind an item (a device: "UTM-30LX firmware 1.2.0 serial H0906078 on
    // /dev/ttyACM0"), shown after its "ok" line and after its failure. Empty: nothing.
    void setDetail(const std::string& name, std::string detail);
    std::size_t size() const { return items_.size(); }

    std::vector<Result> evaluate() const;
    // "<item>: <why>" of the first failing item; nullopt when Good-to-Go.
    std::optional<std::string> firstFailure() const;
    // Evaluates and returns the operator messages due at t (see above).
    std::vector<control::FlightEvent> update(double t);
    bool goodToGo() const { return good_; }

  private:
    struct Item {
        std::string name;
        Check check;
        std::string detail;
    };
    std::string detailOf(const std::string& name) const;
    std::vector<Item> items_;
    double grace_s_;
    std::optional<double> started_;
    bool good_ = false;
    std::string reported_failures_;  // names of the failing items last announced
};

}  // namespace kestrel::safety
