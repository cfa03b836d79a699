// The RLLC handshake (handshake.h, RLLC.md §3): HMAC-SHA256 challenge-response over a fresh nonce.
#include "kestrel/protocol/handshake.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include <array>
#include <stdexcept>

namespace kestrel::rllc {
namespace {

constexpr std::size_t kMinNonceHex = 32;

std::string toHex(const unsigned char* data, std::size_t size) {
    constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    out.reserve(size * 2);
    for (std::size_t i = 0; i < size; ++i) {
        out += kDigits[data[i] >> 4];
        out += kDigits[data[i] & 0x0F];
    }
    return out;
}

bool isLowerHex(std::string_view s) {
    for (char c : s) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    }
    return !s.empty();
}

bool isNonce(std::string_view s) {
    return s.size() >= kMinNonceHex && isLowerHex(s);
}

// "ERR auth wrong key": the server's refusal as it appeared on the wire.
std::string describeErr(const Message& m) {
    std::string out = "server refused: ERR";
    for (const auto& a : m.args)
        out += ' ' + a;
    return out;
}

}  // namespace

std::string_view toString(Role role) {
    return role == Role::Pilot ? "pilot" : "observer";
}

std::optional<Role> roleFromString(std::string_view text) {
    if (text == "pilot") return Role::Pilot;
    if (text == "observer") return Role::Observer;
    return std::nullopt;
}

std::string makeNonce() {
    std::array<unsigned char, 32> bytes{};
    if (RAND_bytes(bytes.data(), static_cast<int>(bytes.size())) != 1) {
        throw std::runtime_error("RAND_bytes failed: no randomness for the RLLC nonce");
    }
    return toHex(bytes.data(), bytes.size());
}

std::string hmacSha256Hex(std::string_view key, std::string_view message) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> mac{};
    unsigned int len = 0;
    const unsigned char* ok = HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()),
                                   reinterpret_cast<const unsigned char*>(message.data()),
                                   message.size(), mac.data(), &len);
    if (ok == nullptr) throw std::runtime_error("HMAC-SHA256 failed");
    return toHex(mac.data(), len);
}

bool macEquals(std::string_view a, std::string_view b) {
    // The length of a MAC is public; only its content must not leak through timing.
    if (a.size() != b.size()) return false;
    return CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

// --- server -------------------------------------------------------------------------------

ServerHandshake::ServerHandshake(std::string key, std::string nonce)
    : key_(std::move(key)), nonce_(std::move(nonce)) {
    if (key_.empty()) throw std::invalid_argument("ServerHandshake: empty key");
    if (!isNonce(nonce_)) {
        throw std::invalid_argument("ServerHandshake: nonce must be >= 32 lowercase hex digits");
    }
}

std::vector<Message> ServerHandshake::greeting(std::string_view banner) {
    if (state_ != State::Greeting) throw std::logic_error("ServerHandshake: greeting sent twice");
    state_ = State::WaitingForAuth;
    Message hello{"HELLO", {std::string(kProtocolVersion)}};
    if (!banner.empty()) hello.args.emplace_back(banner);
    return {hello, Message{"AUTH", {nonce_}}};
}

ServerHandshake::Outcome ServerHandshake::receive(const Message& message) {
    if (state_ != State::WaitingForAuth) {
        throw std::logic_error("ServerHandshake: receive() outside WaitingForAuth");
    }
    Outcome out;
    if (message.verb != "AUTH" || message.args.size() != 1) {
        state_ = State::Failed;
        out.close = true;
        out.reply = makeErr(ErrorCode::Auth,
                            "expected AUTH <mac> before anything else, got " + message.verb);
        return out;
    }
    if (!macEquals(message.args[0], hmacSha256Hex(key_, nonce_))) {
        state_ = State::Failed;
        out.close = true;
        out.reply = makeErr(ErrorCode::Auth, "wrong key (MAC does not match)");
        return out;
    }
    state_ = State::Authenticated;
    out.authenticated = true;
    return out;
}

// --- client -------------------------------------------------------------------------------

ClientHandshake::ClientHandshake(std::string key) : key_(std::move(key)) {
    if (key_.empty()) throw std::invalid_argument("ClientHandshake: empty key");
}

ClientHandshake::Step ClientHandshake::receive(const Message& message) {
    Step step;
    const auto failWith = [&](std::string why) {
        state_ = State::Failed;
        step.done = true;
        step.error = std::move(why);
        return step;
    };
    if (state_ == State::Authenticated || state_ == State::Failed) {
        throw std::logic_error("ClientHandshake: receive() after the handshake finished");
    }
    if (message.verb == "ERR") return failWith(describeErr(message));

    switch (state_) {
        case State::WaitingForHello:
            if (message.verb != "HELLO" || message.args.empty()) {
                return failWith("expected HELLO from the server, got " + message.verb);
            }
            if (message.args[0] != kProtocolVersion) {
                return failWith("unsupported protocol version '" + message.args[0] +
                                "' (this client speaks " + std::string(kProtocolVersion) + ")");
            }
            banner_ = message.args.size() > 1 ? message.args[1] : std::string();
            state_ = State::WaitingForNonce;
            return step;
        case State::WaitingForNonce:
            if (message.verb != "AUTH" || message.args.size() != 1) {
                return failWith("expected AUTH <nonce> from the server, got " + message.verb);
            }
            if (!isNonce(message.args[0])) {
                return failWith("server nonce is not >= 32 lowercase hex digits");
            }
            step.send = Message{"AUTH", {hmacSha256Hex(key_, message.args[0])}};
            state_ = State::WaitingForRole;
            return step;
        case State::WaitingForRole: {
            if (message.verb != "OK" || message.args.empty()) {
                return failWith("expected OK <role> from the server, got " + message.verb);
            }
            const auto role = roleFromString(message.args[0]);
            if (!role) return failWith("server assigned an unknown role '" + message.args[0] + "'");
            role_ = role;
            state_ = State::Authenticated;
            step.done = true;
            return step;
        }
        case State::Authenticated:
        case State::Failed:
            break;
    }
    return step;
}

}  // namespace kestrel::rllc
