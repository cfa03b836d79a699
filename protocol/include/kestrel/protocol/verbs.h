// The RLLC verb table: the single source of truth for every verb and message, its fields, units
// and direction. The parser checks field counts against it; tests check that protocol/RLLC.md and
// the station's console completion list exactly these verbs.
#pragma once

#include <span>
#include <string_view>

namespace kestrel::rllc {

enum class Direction { ClientToServer, ServerToClient, Both };

enum class FieldKind {
    Word,      // one token without spaces
    Number,    // decimal number (SI units or degrees, see `unit`)
    Hex,       // lowercase hexadecimal
    KeyValue,  // zero or more `key=value` tokens (repeats to the end of the line)
    Text,      // free text to the end of the line (spaces allowed); always last
};

struct FieldSpec {
    std::string_view name;
    FieldKind kind;
    std::string_view unit;  // "m", "m/s", "deg", "s", "%", "" when none
    bool optional;          // optional fields come last (before nothing but other optional ones)
    std::string_view description;
};

struct VerbSpec {
    std::string_view verb;  // canonical upper case
    Direction direction;
    std::span<const FieldSpec> fields;
    bool moves_vehicle;     // refused with ERR role for observers
    bool before_auth;       // allowed during the handshake (HELLO, AUTH, OK, ERR)
    bool sim_only;          // only accepted by a daemon running the simulator
    std::string_view issue; // which part of Kestrel defines its behaviour (for the docs table)
    std::string_view summary;
};

std::span<const VerbSpec> verbTable();

// Case-insensitive lookup; nullptr when the verb is not in the protocol.
const VerbSpec* findVerb(std::string_view verb);

// Minimum and maximum number of fields (a KeyValue field makes the maximum unbounded: SIZE_MAX).
std::size_t minFields(const VerbSpec& spec);
std::size_t maxFields(const VerbSpec& spec);

std::string_view toString(Direction d);
std::string_view toString(FieldKind k);

}  // namespace kestrel::rllc
