#include "kestrel/blackbox/log_verbs.h"

#include <charconv>
#include <cstdio>
#include <optional>
#include <string_view>

#include "kestrel/protocol/stream_codec.h"

namespace kestrel::blackbox {
namespace {

using Replies = std::vector<rllc::Message>;

Replies err(rllc::ErrorCode code, std::string text) {
    return {rllc::makeErr(code, text)};
}

// A byte count or offset: a non-negative integer, nothing else.
std::optional<std::uint64_t> parseBytes(std::string_view s) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

std::string fixed(double v, int decimals) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace

std::vector<std::string> logFileFields(const LogFileInfo& f) {
    std::vector<std::string> out{f.name, std::to_string(f.size),
                                 f.recording ? "recording" : "done"};
    if (!f.facts) return out;  // not this run's log: no facts rather than guessed ones
    const LogFacts& k = *f.facts;
    out.push_back("index=" + std::to_string(k.index));
    out.push_back("start_unix=" + fixed(k.start_unix, 3));
    out.push_back("duration_s=" + fixed(k.duration_s, 1));
    out.push_back(std::string("flight=") + (k.flight() ? "yes" : "no"));
    out.push_back("takeoffs=" + std::to_string(k.takeoffs));
    if (k.flight()) out.push_back("takeoff_t=" + fixed(k.takeoff_t, 1));
    out.push_back("airborne_s=" + fixed(k.airborne_s, 1));
    if (f.recording) out.push_back(std::string("in_flight=") + (k.airborne_now ? "yes" : "no"));
    return out;
}

namespace {

Replies list(LogStore& store) {
    std::string error;
    const auto files = store.list(&error);
    if (!files) return err(rllc::ErrorCode::Internal, error);
    Replies result;
    for (const auto& f : *files)
        result.push_back(rllc::Message{"LOGFILE", logFileFields(f)});
    result.push_back(rllc::makeOk("LOG", {"list", std::to_string(files->size())}));
    return result;
}

}  // namespace

Replies handleLog(LogStore& store, const rllc::Message& m) {
    if (m.args.empty()) return err(rllc::ErrorCode::Syntax, "LOG needs an action (list|get|sum)");
    const std::string& action = m.args[0];
    if (action == "list") {
        if (m.args.size() != 1) return err(rllc::ErrorCode::Syntax, "LOG list takes no arguments");
        return list(store);
    }
    if (action != "get" && action != "sum") {
        return err(rllc::ErrorCode::Range, "unknown LOG action '" + action + "' (list|get|sum)");
    }
    if (m.args.size() != 4) {
        return err(rllc::ErrorCode::Syntax, "LOG " + action + " needs <name> <offset> <length>");
    }
    const std::string& name = m.args[1];
    const auto offset = parseBytes(m.args[2]);
    const auto length = parseBytes(m.args[3]);
    if (!offset || !length) {
        return err(rllc::ErrorCode::Range, "offset and length must be whole numbers of bytes");
    }
    if (!LogStore::validName(name)) {
        return err(rllc::ErrorCode::Range, "'" + name + "' is not a log file name");
    }
    std::string error;
    if (action == "sum") {
        if (*offset != 0) {
            return err(rllc::ErrorCode::Range, "LOG sum hashes a prefix: offset must be 0");
        }
        const auto digest = store.sum(name, *length, &error);
        if (!digest) return err(rllc::ErrorCode::Range, error);
        return {rllc::makeOk("LOG", {"sum", name, std::to_string(*length),
                                     digest->done ? "sha256=" + digest->hex
                                                  : "pending=" + std::to_string(digest->hashed)})};
    }
    if (*length > LogStore::kMaxReadBytes) {
        return err(rllc::ErrorCode::Range, "length " + std::to_string(*length) + " exceeds " +
                                               std::to_string(LogStore::kMaxReadBytes) + " B");
    }
    const auto chunk = store.read(name, *offset, *length, &error);
    if (!chunk) return err(rllc::ErrorCode::Range, error);
    Replies result;
    const std::string_view bytes(chunk->bytes);
    for (std::size_t at = 0; at < bytes.size(); at += kLogDataBytesPerLine) {
        result.push_back(
            rllc::Message{"LOGDATA",
                          {name, std::to_string(*offset + at),
                           rllc::base64Encode(bytes.substr(at, kLogDataBytesPerLine))}});
    }
    result.push_back(
        rllc::makeOk("LOG", {"get", name, std::to_string(*offset), std::to_string(bytes.size()),
                             "size=" + std::to_string(chunk->size),
                             std::string("state=") + (chunk->recording ? "recording" : "done")}));
    return result;
}

}  // namespace kestrel::blackbox
