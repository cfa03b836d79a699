// CommandDispatcher: turns one authenticated client's command into its reply lines. Pure: no I/O,
// no clock, no threads of its own — the Session parses the line, calls dispatch() and sends the
// result. Mission scripts can run through the same dispatcher (ARCHITECTURE.md).
//
// The rules, checked in this order against the verb table (protocol/src/verbs.cpp):
//   1. a verb the table sends server→client only (PONG, TEL, STAT, ...)
//        → ERR syntax "<VERB> is sent by the server, not by clients"
//      AUTH (both directions) after the handshake → ERR state "already authenticated ..."
//   2. a moves_vehicle verb from an observer
//        → ERR role "observers cannot <verb>; only the pilot moves the vehicle"
//   3. a sim_only verb while the daemon is not simulating → ERR state "... needs --sim ..."
//   4. a verb with no registered handler
//        → ERR unsupported "<VERB> is part of RLLC/1 but this daemon does not implement it yet"
//   5. otherwise the handler's result.
// Built-in handlers: PING [token] → PONG [token]; STATUS [component] → one STAT line per
// component, then OK STATUS <n>; HELP [verb] → OK HELP <text>; QUIT → OK QUIT, then close.
//
// Threads: register handlers before the server starts. dispatch() runs on the server's I/O
// thread; handlers must not block (hand work to the control loop, e.g. through a queue).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/message.h"
#include "kestrel/server/component_registry.h"

namespace kestrel::server {

// Who sent the command.
struct SessionInfo {
    std::uint64_t id = 0;  // unique per connection for the daemon's lifetime
    rllc::Role role = rllc::Role::Observer;
};

struct DispatchResult {
    std::vector<rllc::Message> replies;  // sent in order
    bool close = false;                  // close the session once the replies are written

    static DispatchResult reply(rllc::Message m) { return DispatchResult{{std::move(m)}, false}; }
};

class CommandDispatcher {
  public:
    using Handler = std::function<DispatchResult(const SessionInfo&, const rllc::Message&)>;

    // Installs the built-in handlers (PING, STATUS, HELP, QUIT). `components` answers STATUS and
    // must outlive the dispatcher.
    explicit CommandDispatcher(const ComponentRegistry& components);

    // Registers (or replaces) the handler of a client→server verb of the table. Throws
    // std::invalid_argument for a verb not in the table or one only the server sends.
    void registerHandler(std::string_view verb, Handler handler);
    bool hasHandler(std::string_view verb) const;

    // Whether the daemon runs the simulator (sim_only verbs are refused otherwise).
    void setSimulating(bool simulating) { simulating_ = simulating; }
    bool simulating() const { return simulating_; }

    // `message` is a parsed line (verb upper case, field count already checked by the parser).
    DispatchResult dispatch(const SessionInfo& session, const rllc::Message& message) const;

    // The text HELP gives: all client verbs, or one verb's fields, units and summary.
    static std::string helpText();
    static std::string helpText(std::string_view verb);  // verb must be in the table

  private:
    DispatchResult status(const rllc::Message& message) const;

    const ComponentRegistry& components_;
    std::map<std::string, Handler, std::less<>> handlers_;
    bool simulating_ = false;
};

}  // namespace kestrel::server
