// RLLC line parser and formatter (RLLC.md §2). Pure functions, no I/O, no locale.
#include "kestrel/protocol/message.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kestrel/protocol/telemetry.h"
#include "kestrel/protocol/verbs.h"

namespace kestrel::rllc {
namespace {

constexpr std::size_t kEchoLimit = 40;  // bytes of offending input quoted in an error text

// Quotes at most kEchoLimit bytes of already validated UTF-8, cut on a character boundary.
std::string echo(std::string_view s) {
    if (s.size() <= kEchoLimit) return std::string(s);
    std::size_t cut = kEchoLimit;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80)
        --cut;
    return std::string(s.substr(0, cut)) + "...";
}

std::string hexByte(unsigned value) {
    constexpr char kDigits[] = "0123456789ABCDEF";
    std::string out = "U+";
    for (int shift = 12; shift >= 0; shift -= 4)
        out += kDigits[(value >> shift) & 0xF];
    return out;
}

// Checks UTF-8 well-formedness (no overlongs, no surrogates, nothing above U+10FFFF) and refuses
// control characters: C0 (including TAB), DEL and C1. Returns an error text or "" when clean.
// Positions in texts are byte positions counted from 1.
std::string checkText(std::string_view s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const std::size_t n = s.size();
    std::size_t i = 0;
    while (i < n) {
        const unsigned b0 = p[i];
        const std::string at = " at byte " + std::to_string(i + 1);
        if (b0 < 0x80) {
            if (b0 < 0x20 || b0 == 0x7F) return "control character " + hexByte(b0) + at;
            ++i;
            continue;
        }
        std::size_t len = 0;
        unsigned cp = 0;
        unsigned min = 0;
        if ((b0 & 0xE0) == 0xC0) {
            len = 2, cp = b0 & 0x1F, min = 0x80;
        } else if ((b0 & 0xF0) == 0xE0) {
            len = 3, cp = b0 & 0x0F, min = 0x800;
        } else if ((b0 & 0xF8) == 0xF0) {
            len = 4, cp = b0 & 0x07, min = 0x10000;
        } else {
            return "invalid UTF-8 lead byte" + at;
        }
        if (i + len > n) return "truncated UTF-8 sequence" + at;
        for (std::size_t k = 1; k < len; ++k) {
            const unsigned b = p[i + k];
            if ((b & 0xC0) != 0x80) return "invalid UTF-8 continuation byte" + at;
            cp = (cp << 6) | (b & 0x3F);
        }
        if (cp < min) return "overlong UTF-8 encoding" + at;
        if (cp >= 0xD800 && cp <= 0xDFFF) return "UTF-8 encoded surrogate " + hexByte(cp) + at;
        if (cp > 0x10FFFF) return "code point above U+10FFFF" + at;
        if (cp >= 0x80 && cp <= 0x9F) return "control character " + hexByte(cp) + at;
        i += len;
    }
    return {};
}

bool isLowerHex(std::string_view s) {
    if (s.empty()) return false;
    for (char c : s) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    }
    return true;
}

// "x y z", "version [banner]", "component [fields...]".
std::string fieldList(const VerbSpec& spec) {
    std::string out;
    for (const auto& f : spec.fields) {
        if (!out.empty()) out += ' ';
        std::string name(f.name);
        if (f.kind == FieldKind::KeyValue) name += "...";
        out += f.optional ? "[" + name + "]" : name;
    }
    return out;
}

std::string countError(const VerbSpec& spec, std::size_t got) {
    const std::size_t lo = minFields(spec);
    const std::size_t hi = maxFields(spec);
    const auto plural = [](std::size_t k) { return k == 1 ? " field" : " fields"; };
    std::string want;
    if (hi == 0) {
        want = "no fields";
    } else if (lo == hi) {
        want = std::to_string(lo) + plural(lo);
    } else if (hi == std::numeric_limits<std::size_t>::max()) {
        want = "at least " + std::to_string(lo) + plural(lo);
    } else {
        want = std::to_string(lo) + " to " + std::to_string(hi) + " fields";
    }
    std::string text = std::string(spec.verb) + " expects " + want;
    if (hi != 0) text += " (" + fieldList(spec) + ")";
    return text + ", got " + std::to_string(got);
}

const FieldSpec& specFor(const VerbSpec& spec, std::size_t index) {
    // Only a trailing KeyValue field repeats, so indexes past the end belong to the last field.
    return index < spec.fields.size() ? spec.fields[index] : spec.fields.back();
}

ParseResult fail(ErrorCode code, std::string text) {
    ParseResult r;
    r.error = ParseError{code, std::move(text)};
    return r;
}

}  // namespace

std::string_view toString(ErrorCode code) {
    switch (code) {
        case ErrorCode::Syntax:
            return "syntax";
        case ErrorCode::Unknown:
            return "unknown";
        case ErrorCode::Range:
            return "range";
        case ErrorCode::Role:
            return "role";
        case ErrorCode::State:
            return "state";
        case ErrorCode::Auth:
            return "auth";
        case ErrorCode::TooLong:
            return "toolong";
        case ErrorCode::Unsupported:
            return "unsupported";
        case ErrorCode::Busy:
            return "busy";
        case ErrorCode::Internal:
            return "internal";
    }
    return "internal";
}

std::optional<ErrorCode> errorCodeFromString(std::string_view text) {
    for (ErrorCode c : {ErrorCode::Syntax, ErrorCode::Unknown, ErrorCode::Range, ErrorCode::Role,
                        ErrorCode::State, ErrorCode::Auth, ErrorCode::TooLong,
                        ErrorCode::Unsupported, ErrorCode::Busy, ErrorCode::Internal}) {
        if (toString(c) == text) return c;
    }
    return std::nullopt;
}

ParseResult parseLine(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() > kMaxLineBytes) {
        return fail(ErrorCode::TooLong, "line is " + std::to_string(line.size()) +
                                            " bytes, the limit is " +
                                            std::to_string(kMaxLineBytes));
    }
    if (line.empty()) return fail(ErrorCode::Syntax, "empty line");
    if (std::string bad = checkText(line); !bad.empty()) return fail(ErrorCode::Syntax, bad);
    if (line.front() == ' ') return fail(ErrorCode::Syntax, "leading space at byte 1");

    const std::size_t n = line.size();
    std::size_t pos = line.find(' ');
    if (pos == std::string_view::npos) pos = n;
    const std::string_view verb = line.substr(0, pos);
    const VerbSpec* spec = findVerb(verb);
    if (spec == nullptr) return fail(ErrorCode::Unknown, "unknown verb '" + echo(verb) + "'");

    std::size_t text_index = std::string_view::npos;
    for (std::size_t i = 0; i < spec->fields.size(); ++i) {
        if (spec->fields[i].kind == FieldKind::Text) text_index = i;
    }

    Message msg;
    msg.verb = std::string(spec->verb);
    while (pos < n) {  // line[pos] is the separating space
        const std::size_t start = pos + 1;
        if (start == n)
            return fail(ErrorCode::Syntax, "trailing space at byte " + std::to_string(n));
        if (line[start] == ' ') {
            return fail(ErrorCode::Syntax, "double space at byte " + std::to_string(start + 1));
        }
        if (msg.args.size() == text_index) {
            msg.args.emplace_back(line.substr(start));
            if (line.back() == ' ') {
                return fail(ErrorCode::Syntax, "trailing space at byte " + std::to_string(n));
            }
            break;
        }
        std::size_t end = line.find(' ', start);
        if (end == std::string_view::npos) end = n;
        msg.args.emplace_back(line.substr(start, end - start));
        pos = end;
    }

    if (msg.args.size() < minFields(*spec) || msg.args.size() > maxFields(*spec)) {
        return fail(ErrorCode::Syntax, countError(*spec, msg.args.size()));
    }

    for (std::size_t i = 0; i < msg.args.size(); ++i) {
        const FieldSpec& field = specFor(*spec, i);
        const std::string& arg = msg.args[i];
        switch (field.kind) {
            case FieldKind::Number:
                if (!parseNumber(arg)) {
                    return fail(ErrorCode::Syntax, "field '" + std::string(field.name) +
                                                       "' is not a number: '" + echo(arg) + "'");
                }
                break;
            case FieldKind::Hex:
                if (!isLowerHex(arg)) {
                    return fail(ErrorCode::Syntax, "field '" + std::string(field.name) +
                                                       "' is not lowercase hex: '" + echo(arg) +
                                                       "'");
                }
                break;
            case FieldKind::KeyValue: {
                std::string error;
                if (!parseKeyValues(msg.args, i, &error)) return fail(ErrorCode::Syntax, error);
                i = msg.args.size();  // the KeyValue field takes the rest
                break;
            }
            case FieldKind::Word:
            case FieldKind::Text:
                break;
        }
    }

    ParseResult r;
    r.message = std::move(msg);
    return r;
}

std::string formatLine(const Message& message) {
    const VerbSpec* spec = findVerb(message.verb);
    if (spec == nullptr) {
        throw std::invalid_argument("formatLine: unknown verb '" + echo(message.verb) + "'");
    }
    Message canonical{std::string(spec->verb), message.args};
    std::string line = canonical.verb;
    for (std::size_t i = 0; i < canonical.args.size(); ++i) {
        const std::string& arg = canonical.args[i];
        if (spec->fields.empty()) break;  // the count check below reports it
        const FieldSpec& field = specFor(*spec, i);
        if (arg.empty()) {
            throw std::invalid_argument("formatLine: " + canonical.verb + " field '" +
                                        std::string(field.name) + "' is empty");
        }
        if (field.kind != FieldKind::Text && arg.find(' ') != std::string::npos) {
            throw std::invalid_argument("formatLine: " + canonical.verb + " field '" +
                                        std::string(field.name) + "' contains a space");
        }
    }
    for (const auto& arg : canonical.args)
        line += ' ' + arg;
    // The parser is the definition of a valid line: whatever it refuses or reads differently
    // (bad UTF-8, control characters, counts, numbers, length) cannot be sent.
    ParseResult parsed = parseLine(line);
    if (!parsed.ok()) throw std::invalid_argument("formatLine: " + parsed.error.text);
    if (*parsed.message != canonical) {
        throw std::invalid_argument("formatLine: " + canonical.verb +
                                    " fields would not read back as given");
    }
    return line;
}

Message makeOk(std::string_view verb, std::vector<std::string> extra) {
    Message m{"OK", {std::string(verb)}};
    if (!extra.empty()) {
        std::string detail;
        for (const auto& e : extra) {
            if (!detail.empty()) detail += ' ';
            detail += e;
        }
        m.args.push_back(std::move(detail));
    }
    return m;
}

Message makeErr(ErrorCode code, std::string_view text) {
    // The reason often comes from an exception or a user's input: make it one clean line so the
    // reply can always be formatted (control characters and runs of spaces become one space).
    std::string clean;
    for (char c : text) {
        const bool space = static_cast<unsigned char>(c) < 0x20 || c == 0x7F || c == ' ';
        if (space) {
            if (!clean.empty() && clean.back() != ' ') clean += ' ';
        } else {
            clean += c;
        }
    }
    while (!clean.empty() && clean.back() == ' ')
        clean.pop_back();
    if (clean.empty()) clean = "(no reason given)";
    const std::size_t room = kMaxLineBytes - 4 - toString(code).size() - 1;  // "ERR " code ' '
    if (clean.size() > room) {
        std::size_t cut = room;
        while (cut > 0 && (static_cast<unsigned char>(clean[cut]) & 0xC0) == 0x80)
            --cut;
        clean.resize(cut);
    }
    return Message{"ERR", {std::string(toString(code)), std::move(clean)}};
}

std::string formatNumber(double value, int decimals) {
    if (!std::isfinite(value)) throw std::invalid_argument("formatNumber: value is not finite");
    if (decimals > 17) throw std::invalid_argument("formatNumber: more than 17 decimals");
    char buf[512];
    const auto res = decimals < 0 ? std::to_chars(buf, buf + sizeof buf, value)
                                  : std::to_chars(buf, buf + sizeof buf, value,
                                                  std::chars_format::fixed, decimals);
    if (res.ec != std::errc()) throw std::invalid_argument("formatNumber: does not fit");
    std::string out(buf, res.ptr);
    // "-0.000" reads as a surprise on a display; a rounded-away sign carries no information.
    if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
    return out;
}

std::optional<double> parseNumber(std::string_view text) {
    // Grammar (RLLC.md §2.4): -?DIGITS[.DIGITS][(e|E)[+|-]DIGITS]. No '+', no bare '.', no
    // inf/nan, no hex: every implementation's number reader agrees on these.
    std::size_t i = 0;
    const std::size_t n = text.size();
    const auto digits = [&] {
        const std::size_t start = i;
        while (i < n && text[i] >= '0' && text[i] <= '9')
            ++i;
        return i > start;
    };
    if (i < n && text[i] == '-') ++i;
    if (!digits()) return std::nullopt;
    if (i < n && text[i] == '.') {
        ++i;
        if (!digits()) return std::nullopt;
    }
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
        if (!digits()) return std::nullopt;
    }
    if (i != n) return std::nullopt;
    double value = 0;
    const auto res = std::from_chars(text.data(), text.data() + n, value);
    if (res.ec != std::errc() || res.ptr != text.data() + n || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

}  // namespace kestrel::rllc
