// RLLC messages: one line = one verb and its fields. Pure data, no I/O.
//
// Wire rules (protocol/RLLC.md §2): UTF-8, fields separated by single spaces, the line's content
// (without its `\n` or `\r\n` terminator) at most kMaxLineBytes. Verbs are case-insensitive on the
// wire and canonical upper case in a Message. Numbers are SI (m, m/s, s), angles in degrees.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel::rllc {

inline constexpr std::size_t kMaxLineBytes = 4096;
inline constexpr std::string_view kProtocolVersion = "RLLC/1";

// ERR codes (RLLC.md §4). The wire spelling is the lower-case name given by toString().
enum class ErrorCode {
    Syntax,       // malformed line: bad UTF-8, double spaces, wrong field count, bad number
    Unknown,      // verb not in the protocol
    Range,        // a value outside its allowed range (geofence, limits)
    Role,         // the session's role may not do this (an observer moving the vehicle)
    State,        // not possible in the current state (not airborne, checklist not passed)
    Auth,         // handshake failed; the server closes the connection
    TooLong,      // line longer than kMaxLineBytes; the line is dropped, the connection stays
    Unsupported,  // verb is in the protocol but this server does not implement it (yet)
    Busy,         // server refuses for load reasons (too many clients, rate limit)
    Internal,     // server-side failure; the command had no effect
};

std::string_view toString(ErrorCode code);
std::optional<ErrorCode> errorCodeFromString(std::string_view text);

// A parsed line. `args` are the fields after the verb; for verbs whose last field is free text
// (HELLO, ERR, MSG) that field holds the rest of the line, spaces included.
struct Message {
    std::string verb;
    std::vector<std::string> args;

    bool operator==(const Message&) const = default;
};

// Why a line was refused by the parser; `code` is what the server answers with.
struct ParseError {
    ErrorCode code = ErrorCode::Syntax;
    std::string text;  // precise, human-readable, single line
};

struct ParseResult {
    std::optional<Message> message;
    ParseError error;  // meaningful only when !message

    bool ok() const { return message.has_value(); }
};

// Parses one line (terminator already removed; a trailing '\r' is tolerated and removed).
// Checks UTF-8, control characters (TAB included), length, single-space separation, that the
// verb is in the verb table, the field count against the table, and each field's syntax: Number
// fields must satisfy parseNumber, Hex fields be lowercase hex, KeyValue fields be key=value
// tokens with distinct keys. Range checks and word vocabularies (modes, ERR codes) are left to
// the typed decoders and the server.
ParseResult parseLine(std::string_view line);

// Formats a message as a line without terminator. Throws std::invalid_argument if a field is empty,
// contains a space (except a free-text last field), a control character, or the result is too long.
std::string formatLine(const Message& message);

// Convenience builders for the replies every command gets. makeOk joins `extra` with single
// spaces into the OK detail field. makeErr turns control characters and runs of spaces in `text`
// into one space, trims it, uses "(no reason given)" when empty and truncates it to fit a line,
// so its result always formats.
Message makeOk(std::string_view verb, std::vector<std::string> extra = {});
Message makeErr(ErrorCode code, std::string_view text);

// Numbers on the wire (RLLC.md §2.4): locale-independent. `decimals` >= 0 (at most 17) gives
// fixed notation with that many decimals ("-0.000" is written "0.000"); `decimals` < 0 the
// shortest text that reads back to the same double (may use an exponent, e.g. "1e+20").
// Throws std::invalid_argument for inf/nan or decimals > 17.
std::string formatNumber(double value, int decimals);
// Accepts exactly -?DIGITS[.DIGITS][(e|E)[+|-]DIGITS]: no leading '+', no bare ".5" or "5.",
// no inf/nan/hex, no spaces or trailing junk, nothing out of double's range.
std::optional<double> parseNumber(std::string_view text);

}  // namespace kestrel::rllc
