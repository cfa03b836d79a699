// LineFramer: chunk boundaries anywhere, CRLF, overlong lines reported once with recovery.
#include <gtest/gtest.h>

#include "kestrel/protocol/line_framer.h"

namespace kestrel::rllc {
namespace {

using Kind = LineFramer::Event::Kind;

std::vector<LineFramer::Event> feedChunks(LineFramer& f, const std::vector<std::string>& chunks) {
    std::vector<LineFramer::Event> out;
    for (const auto& c : chunks)
        f.feed(c, out);
    return out;
}

std::vector<std::string> lines(const std::vector<LineFramer::Event>& events) {
    std::vector<std::string> out;
    for (const auto& e : events)
        out.push_back(e.kind == Kind::Line ? e.line : "<toolong>");
    return out;
}

TEST(LineFramer, SeveralLinesInOneChunkWithMixedTerminators) {
    LineFramer f;
    const auto ev = feedChunks(f, {"PING a\nPONG b\r\n\nTEL t=1\r\nHAL"});
    EXPECT_EQ(lines(ev), (std::vector<std::string>{"PING a", "PONG b", "", "TEL t=1"}));
    EXPECT_EQ(f.pending(), 3u);
}

TEST(LineFramer, SplitAtEveryBytePosition) {
    const std::string input = "HELLO RLLC/1 kestrel\r\nAUTH 0a1b\nMSG info Server Höhe ✓\r\n";
    const std::vector<std::string> expected = {"HELLO RLLC/1 kestrel", "AUTH 0a1b",
                                               "MSG info Server Höhe ✓"};
    for (std::size_t cut = 0; cut <= input.size(); ++cut) {
        LineFramer f;
        const auto ev = feedChunks(f, {input.substr(0, cut), input.substr(cut)});
        EXPECT_EQ(lines(ev), expected) << "cut at " << cut;
        EXPECT_EQ(f.pending(), 0u);
    }
    LineFramer bytewise;
    std::vector<LineFramer::Event> ev;
    for (char c : input)
        bytewise.feed(std::string_view(&c, 1), ev);
    EXPECT_EQ(lines(ev), expected);
}

TEST(LineFramer, LimitIsOnContentWithoutTerminator) {
    LineFramer f(8);
    const auto ev = feedChunks(f, {"12345678\n", "12345678\r\n", "123456789\n", "1234567\r\r\n"});
    EXPECT_EQ(lines(ev),
              (std::vector<std::string>{"12345678", "12345678", "<toolong>", "1234567\r"}));
}

TEST(LineFramer, OverlongLineReportedOnceThenRecovers) {
    for (std::size_t chunk : {1u, 3u, 7u, 100u, 100000u}) {
        LineFramer f(16);
        const std::string input =
            std::string(5000, 'x') + "\nPING ok\n" + std::string(17, 'y') + "\r\nPONG\n";
        std::vector<LineFramer::Event> ev;
        for (std::size_t i = 0; i < input.size(); i += chunk) {
            f.feed(std::string_view(input).substr(i, chunk), ev);
            EXPECT_LE(f.pending(), 17u + chunk);
        }
        EXPECT_EQ(lines(ev),
                  (std::vector<std::string>{"<toolong>", "PING ok", "<toolong>", "PONG"}))
            << "chunk " << chunk;
    }
}

TEST(LineFramer, ResetDropsPartialInput) {
    LineFramer f(4);
    std::vector<LineFramer::Event> ev;
    f.feed("abcdefgh", ev);  // overlong, now discarding
    ASSERT_EQ(ev.size(), 1u);
    f.reset();
    f.feed("ok\n", ev);
    EXPECT_EQ(lines(ev), (std::vector<std::string>{"<toolong>", "ok"}));
}

}  // namespace
}  // namespace kestrel::rllc
