// Handshake: both state machines talking through the real formatter and parser.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "kestrel/protocol/handshake.h"

namespace kestrel::rllc {
namespace {

// The worked example of RLLC.md §3.
constexpr const char* kSpecKey = "5c0ffee5b16b00b5d15ea5edfacade00c0ffee5b16b00b5d15ea5edfacade00";
constexpr const char* kSpecNonce =
    "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff";
constexpr const char* kSpecMac = "6686daaeff401dc5a86a4233f862dee6a5e260b1bdc2d4637ed54f75c188d24c";

Message wire(const Message& m) {  // what the peer sees: format, then parse
    const ParseResult r = parseLine(formatLine(m));
    EXPECT_TRUE(r.ok()) << r.error.text;
    return *r.message;
}

TEST(Hmac, Rfc4231TestCases) {
    // RFC 4231 test case 1 and 2.
    EXPECT_EQ(hmacSha256Hex(std::string(20, '\x0b'), "Hi There"),
              "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
    EXPECT_EQ(hmacSha256Hex("Jefe", "what do ya want for nothing?"),
              "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(Hmac, SpecWorkedExample) {
    EXPECT_EQ(hmacSha256Hex(kSpecKey, kSpecNonce), kSpecMac);
}

TEST(Hmac, MacEquals) {
    EXPECT_TRUE(macEquals(kSpecMac, kSpecMac));
    std::string other = kSpecMac;
    other.back() = '0';
    EXPECT_FALSE(macEquals(kSpecMac, other));
    EXPECT_FALSE(macEquals(kSpecMac, std::string(kSpecMac).substr(0, 63)));
    EXPECT_FALSE(macEquals("", "a"));
    EXPECT_TRUE(macEquals("", ""));
}

TEST(Nonce, FreshLowercaseHex) {
    std::set<std::string> seen;
    for (int i = 0; i < 16; ++i) {
        const std::string n = makeNonce();
        ASSERT_EQ(n.size(), 64u);
        EXPECT_EQ(n.find_first_not_of("0123456789abcdef"), std::string::npos);
        seen.insert(n);
    }
    EXPECT_EQ(seen.size(), 16u);
}

TEST(Roles, WireNames) {
    EXPECT_EQ(toString(Role::Pilot), "pilot");
    EXPECT_EQ(toString(Role::Observer), "observer");
    EXPECT_EQ(roleFromString("observer"), Role::Observer);
    EXPECT_FALSE(roleFromString("Pilot"));
}

TEST(Handshake, RightKeyAuthenticates) {
    ServerHandshake server(kSpecKey, kSpecNonce);
    ClientHandshake client(kSpecKey);
    const auto greeting = server.greeting("kestrel-onboard 0.1.0");
    ASSERT_EQ(greeting.size(), 2u);
    EXPECT_EQ(formatLine(greeting[0]), "HELLO RLLC/1 kestrel-onboard 0.1.0");
    EXPECT_EQ(formatLine(greeting[1]), std::string("AUTH ") + kSpecNonce);
    EXPECT_EQ(server.state(), ServerHandshake::State::WaitingForAuth);

    auto step = client.receive(wire(greeting[0]));
    EXPECT_FALSE(step.send);
    EXPECT_FALSE(step.done);
    EXPECT_EQ(client.serverBanner(), "kestrel-onboard 0.1.0");
    step = client.receive(wire(greeting[1]));
    ASSERT_TRUE(step.send);
    EXPECT_EQ(formatLine(*step.send), std::string("AUTH ") + kSpecMac);

    const auto outcome = server.receive(wire(*step.send));
    EXPECT_TRUE(outcome.authenticated);
    EXPECT_FALSE(outcome.close);
    EXPECT_FALSE(outcome.reply);
    EXPECT_EQ(server.state(), ServerHandshake::State::Authenticated);

    step = client.receive(wire(makeOk("observer")));
    EXPECT_TRUE(step.done);
    EXPECT_TRUE(step.error.empty());
    EXPECT_EQ(client.state(), ClientHandshake::State::Authenticated);
    EXPECT_EQ(client.role(), Role::Observer);
}

TEST(Handshake, WrongKeyFailsAndClientReportsServerText) {
    ServerHandshake server(kSpecKey, makeNonce());
    ClientHandshake client("not the key");
    const auto greeting = server.greeting("");
    EXPECT_EQ(formatLine(greeting[0]), "HELLO RLLC/1");
    client.receive(wire(greeting[0]));
    const auto step = client.receive(wire(greeting[1]));
    ASSERT_TRUE(step.send);
    const auto outcome = server.receive(wire(*step.send));
    EXPECT_FALSE(outcome.authenticated);
    EXPECT_TRUE(outcome.close);
    ASSERT_TRUE(outcome.reply);
    EXPECT_EQ(formatLine(*outcome.reply), "ERR auth wrong key (MAC does not match)");
    EXPECT_EQ(server.state(), ServerHandshake::State::Failed);

    const auto end = client.receive(wire(*outcome.reply));
    EXPECT_TRUE(end.done);
    EXPECT_EQ(client.state(), ClientHandshake::State::Failed);
    EXPECT_NE(end.error.find("ERR auth wrong key"), std::string::npos) << end.error;
    EXPECT_THROW(client.receive(wire(makeOk("pilot"))), std::logic_error);
}

TEST(Handshake, AnythingButAuthBeforeLoginFails) {
    for (const char* line : {"PING", "TAKEOFF 1.0", "STATUS", "QUIT"}) {
        ServerHandshake server(kSpecKey, makeNonce());
        server.greeting("x");
        const auto outcome = server.receive(*parseLine(line).message);
        EXPECT_FALSE(outcome.authenticated);
        EXPECT_TRUE(outcome.close);
        ASSERT_TRUE(outcome.reply);
        EXPECT_EQ(outcome.reply->args[0], "auth");
        EXPECT_NE(outcome.reply->args[1].find("expected AUTH"), std::string::npos);
        EXPECT_THROW(server.receive(*parseLine("AUTH ab").message), std::logic_error);
    }
}

TEST(Handshake, ReplayedMacAgainstAnotherNonceFails) {
    // A MAC recorded from one connection must not open another: each nonce is fresh.
    ServerHandshake first(kSpecKey, kSpecNonce);
    first.greeting("");
    ASSERT_TRUE(first.receive(Message{"AUTH", {kSpecMac}}).authenticated);

    ServerHandshake second(kSpecKey, makeNonce());
    second.greeting("");
    const auto outcome = second.receive(Message{"AUTH", {kSpecMac}});
    EXPECT_FALSE(outcome.authenticated);
    EXPECT_TRUE(outcome.close);
}

TEST(Handshake, ClientRefusesProtocolViolations) {
    {
        ClientHandshake c(kSpecKey);
        const auto s = c.receive(*parseLine("HELLO RLLC/2 future server").message);
        EXPECT_TRUE(s.done);
        EXPECT_NE(s.error.find("unsupported protocol version 'RLLC/2'"), std::string::npos);
    }
    {
        ClientHandshake c(kSpecKey);
        const auto s = c.receive(*parseLine("TEL t=0").message);
        EXPECT_TRUE(s.done);
        EXPECT_NE(s.error.find("expected HELLO"), std::string::npos);
    }
    {
        ClientHandshake c(kSpecKey);
        c.receive(*parseLine("HELLO RLLC/1").message);
        const auto s = c.receive(*parseLine("AUTH 0123abcd").message);  // too short a nonce
        EXPECT_TRUE(s.done);
        EXPECT_FALSE(s.send);
        EXPECT_NE(s.error.find("nonce"), std::string::npos);
    }
    {
        ClientHandshake c(kSpecKey);
        const auto s = c.receive(*parseLine("ERR busy too many clients").message);
        EXPECT_TRUE(s.done);
        EXPECT_NE(s.error.find("ERR busy too many clients"), std::string::npos);
    }
    {
        ClientHandshake c(kSpecKey);
        c.receive(*parseLine("HELLO RLLC/1").message);
        c.receive(Message{"AUTH", {kSpecNonce}});
        const auto s = c.receive(*parseLine("OK admin").message);
        EXPECT_TRUE(s.done);
        EXPECT_EQ(c.state(), ClientHandshake::State::Failed);
        EXPECT_NE(s.error.find("unknown role 'admin'"), std::string::npos);
    }
}

TEST(Handshake, ConstructorsRefuseUnusableInput) {
    EXPECT_THROW(ServerHandshake("", kSpecNonce), std::invalid_argument);
    EXPECT_THROW(ServerHandshake(kSpecKey, "abc"), std::invalid_argument);
    EXPECT_THROW(ServerHandshake(kSpecKey, std::string(64, 'A')), std::invalid_argument);
    EXPECT_THROW(ClientHandshake(""), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::rllc
