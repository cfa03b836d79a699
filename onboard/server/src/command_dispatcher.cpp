#include "kestrel/server/command_dispatcher.h"

#include <stdexcept>

#include "kestrel/protocol/telemetry.h"
#include "kestrel/protocol/verbs.h"

namespace kestrel::server {
namespace {

using rllc::ErrorCode;
using rllc::makeErr;
using rllc::makeOk;

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) {
        if (!out.empty()) out += ", ";
        out += n;
    }
    return out.empty() ? "none" : out;
}

}  // namespace

CommandDispatcher::CommandDispatcher(const ComponentRegistry& components)
    : components_(components) {
    registerHandler("PING", [](const SessionInfo&, const rllc::Message& m) {
        return DispatchResult::reply(rllc::Message{"PONG", m.args});
    });
    registerHandler("STATUS",
                    [this](const SessionInfo&, const rllc::Message& m) { return status(m); });
    registerHandler("HELP", [](const SessionInfo&, const rllc::Message& m) {
        if (m.args.empty()) return DispatchResult::reply(makeOk("HELP", {helpText()}));
        if (rllc::findVerb(m.args[0]) == nullptr) {
            return DispatchResult::reply(
                makeErr(ErrorCode::Unknown, "HELP: '" + m.args[0] + "' is not an RLLC/1 verb"));
        }
        return DispatchResult::reply(makeOk("HELP", {helpText(m.args[0])}));
    });
    registerHandler("QUIT", [](const SessionInfo&, const rllc::Message&) {
        return DispatchResult{{makeOk("QUIT")}, true};
    });
}

void CommandDispatcher::registerHandler(std::string_view verb, Handler handler) {
    const rllc::VerbSpec* spec = rllc::findVerb(verb);
    if (spec == nullptr) {
        throw std::invalid_argument("cannot register '" + std::string(verb) +
                                    "': not an RLLC/1 verb");
    }
    if (spec->direction != rllc::Direction::ClientToServer) {
        throw std::invalid_argument("cannot register '" + std::string(spec->verb) +
                                    "': clients do not send it");
    }
    if (!handler) throw std::invalid_argument("empty handler for " + std::string(spec->verb));
    handlers_[std::string(spec->verb)] = std::move(handler);
}

bool CommandDispatcher::hasHandler(std::string_view verb) const {
    const rllc::VerbSpec* spec = rllc::findVerb(verb);
    return spec != nullptr && handlers_.find(spec->verb) != handlers_.end();
}

DispatchResult CommandDispatcher::dispatch(const SessionInfo& session,
                                           const rllc::Message& message) const {
    const rllc::VerbSpec* spec = rllc::findVerb(message.verb);
    if (spec == nullptr) {
        // The parser refuses these already; kept so that dispatch() is total.
        return DispatchResult::reply(
            makeErr(ErrorCode::Unknown, "'" + message.verb + "' is not an RLLC/1 verb"));
    }
    const std::string verb(spec->verb);
    if (spec->direction == rllc::Direction::ServerToClient) {
        return DispatchResult::reply(
            makeErr(ErrorCode::Syntax, verb + " is sent by the server, not by clients"));
    }
    if (spec->direction == rllc::Direction::Both) {  // AUTH: only during the handshake
        return DispatchResult::reply(makeErr(
            ErrorCode::State,
            verb + " is only valid during the handshake; this session is already authenticated"));
    }
    if (spec->moves_vehicle && session.role != rllc::Role::Pilot) {
        return DispatchResult::reply(
            makeErr(ErrorCode::Role,
                    "observers cannot " + lower(verb) + "; only the pilot moves the vehicle"));
    }
    if (spec->sim_only && !simulating_) {
        return DispatchResult::reply(makeErr(
            ErrorCode::State, verb + " needs the simulator, which this daemon is not running"));
    }
    const auto it = handlers_.find(verb);
    if (it == handlers_.end()) {
        return DispatchResult::reply(
            makeErr(ErrorCode::Unsupported,
                    verb + " is part of RLLC/1 but this daemon does not implement it yet"));
    }
    return it->second(session, message);
}

DispatchResult CommandDispatcher::status(const rllc::Message& message) const {
    std::vector<std::string> names;
    if (message.args.empty()) {
        names = components_.names();
    } else {
        const std::string wanted = lower(message.args[0]);
        if (!components_.contains(wanted)) {
            return DispatchResult::reply(
                makeErr(ErrorCode::Range, "STATUS: no component '" + message.args[0] +
                                              "'; components: " + joinNames(components_.names())));
        }
        names.push_back(wanted);
    }
    DispatchResult result;
    for (const auto& name : names) {
        rllc::Message stat{"STAT", {name}};
        for (auto& field : rllc::formatKeyValues(components_.report(name))) {
            stat.args.push_back(std::move(field));
        }
        result.replies.push_back(std::move(stat));
    }
    result.replies.push_back(makeOk("STATUS", {std::to_string(names.size())}));
    return result;
}

std::string CommandDispatcher::helpText() {
    std::string out = "client verbs:";
    for (const auto& spec : rllc::verbTable()) {
        if (spec.direction == rllc::Direction::ServerToClient) continue;
        out += ' ';
        out += spec.verb;
    }
    out += " (HELP <verb> describes one)";
    return out;
}

std::string CommandDispatcher::helpText(std::string_view verb) {
    const rllc::VerbSpec* spec = rllc::findVerb(verb);
    if (spec == nullptr) throw std::invalid_argument("not an RLLC/1 verb: " + std::string(verb));
    std::string out(spec->verb);
    for (const auto& f : spec->fields) {
        out += f.optional ? " [" : " <";
        out += f.name;
        if (!f.unit.empty()) {
            out += ':';
            out += f.unit;
        }
        out += f.optional ? "]" : ">";
    }
    out += " - ";
    out += spec->summary;
    out += " (";
    out += spec->direction == rllc::Direction::Both ? "both directions" : "client to server";
    if (spec->moves_vehicle) out += ", pilot only";
    if (spec->sim_only) out += ", simulation only";
    out += ")";
    return out;
}

}  // namespace kestrel::server
