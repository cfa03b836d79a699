// The RLLC handshake (RLLC.md §3), as two pure state machines; the caller moves the lines.
//
//   S: HELLO RLLC/1 <free text>
//   S: AUTH <nonce>            fresh per connection, 64 lowercase hex characters (32 random bytes)
//   C: AUTH <mac>              lowercase hex HMAC-SHA256(key, nonce as ASCII)
//   S: OK <role>               pilot | observer
//   or S: ERR auth <text>      and the server closes the connection
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/protocol/message.h"

namespace kestrel::rllc {

enum class Role { Pilot, Observer };
std::string_view toString(Role role);
std::optional<Role> roleFromString(std::string_view text);

// 32 random bytes from OpenSSL's CSPRNG as 64 lowercase hex characters.
std::string makeNonce();

// Lowercase hex HMAC-SHA256(key, message).
std::string hmacSha256Hex(std::string_view key, std::string_view message);

// Constant-time comparison of two MAC strings (CRYPTO_memcmp; lengths compared first).
bool macEquals(std::string_view a, std::string_view b);

class ServerHandshake {
public:
    enum class State { Greeting, WaitingForAuth, Authenticated, Failed };

    // Throws std::invalid_argument for an empty key or a nonce that is not >= 32 lowercase hex.
    ServerHandshake(std::string key, std::string nonce);

    // The two greeting lines (HELLO, AUTH); moves to WaitingForAuth.
    std::vector<Message> greeting(std::string_view banner);

    struct Outcome {
        bool authenticated = false;
        bool close = false;            // the server must close the connection after `reply`
        std::optional<Message> reply;  // ERR auth ... on failure; none on success (the server
                                       // assigns the role and sends OK <role> itself)
    };
    // Feeds one parsed client message while WaitingForAuth. Anything but a correct `AUTH <mac>`
    // fails the handshake (ERR auth + close). PING is answered with ERR auth as well: nothing but
    // AUTH is accepted before authentication.
    // Calling it in any other state is a programming error (std::logic_error).
    Outcome receive(const Message& message);

    State state() const { return state_; }
    const std::string& nonce() const { return nonce_; }

private:
    std::string key_;
    std::string nonce_;
    State state_ = State::Greeting;
};

class ClientHandshake {
public:
    enum class State { WaitingForHello, WaitingForNonce, WaitingForRole, Authenticated, Failed };

    explicit ClientHandshake(std::string key);  // throws std::invalid_argument for an empty key

    struct Step {
        std::optional<Message> send;  // line to send to the server, if any
        bool done = false;            // Authenticated or Failed reached with this message
        std::string error;            // why it failed (server's ERR text or a protocol violation)
    };
    // Feeds each server line until `done`; ERR at any step fails with the server's line in
    // `error`. Calling it after `done` is a programming error (std::logic_error).
    Step receive(const Message& message);

    State state() const { return state_; }
    std::optional<Role> role() const { return role_; }
    const std::string& serverBanner() const { return banner_; }

private:
    std::string key_;
    State state_ = State::WaitingForHello;
    std::optional<Role> role_;
    std::string banner_;
};

}  // namespace kestrel::rllc
