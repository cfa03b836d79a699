// RLLC line framer, parser, formatter and the typed decoders (TEL, MSG, SCAN, MAP), plus the
// server handshake: everything a hostile client's bytes reach before any command handler.
// Invariants checked: framing does not depend on how the bytes are split; a parsed line formats
// back to a line that parses to the same message; the decoders never crash or throw.
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_target.h"
#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/line_framer.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"

namespace {

using kestrel::rllc::LineFramer;

bool sameEvents(const std::vector<LineFramer::Event>& a, const std::vector<LineFramer::Event>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].kind != b[i].kind || a[i].line != b[i].line) return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace rllc = kestrel::rllc;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);

    // Framing: at once, and in chunks of 1..8 bytes chosen by the input; a small limit too, so
    // the over-long path is reached with short inputs.
    for (const std::size_t limit : {rllc::kMaxLineBytes, std::size_t{16}}) {
        LineFramer whole(limit), pieces(limit);
        std::vector<LineFramer::Event> a, b;
        whole.feed(bytes, a);
        const std::size_t chunk = size == 0 ? 1 : (data[0] % 8) + 1;
        for (std::size_t i = 0; i < size; i += chunk)
            pieces.feed(bytes.substr(i, chunk), b);
        fuzzCheck(sameEvents(a, b), "framing depends on how the bytes are split");
        for (const auto& e : a) {
            if (e.kind == LineFramer::Event::Kind::Line) {
                fuzzCheck(e.line.size() <= limit, "framed line longer than the limit");
            }
        }
    }

    // Each line as the server's session sees it.
    LineFramer framer(rllc::kMaxLineBytes);
    std::vector<LineFramer::Event> events;
    framer.feed(bytes, events);
    rllc::ServerHandshake handshake("fuzz-key", std::string(64, 'a'));
    handshake.greeting("fuzz");
    for (const auto& e : events) {
        if (e.kind != LineFramer::Event::Kind::Line) continue;
        const rllc::ParseResult parsed = rllc::parseLine(e.line);
        if (!parsed.ok()) {
            fuzzCheck(!parsed.error.text.empty(), "a parse error without a reason");
            continue;
        }
        const rllc::Message& m = *parsed.message;
        const std::string again = rllc::formatLine(m);
        const rllc::ParseResult reparsed = rllc::parseLine(again);
        fuzzCheck(reparsed.ok() && *reparsed.message == m,
                  "format(parse(line)) does not round-trip");
        std::string error;
        if (m.verb == "TEL") (void)rllc::telemetryFromMessage(m, &error);
        if (m.verb == "MSG") (void)rllc::logMessageFromMessage(m, &error);
        if (m.verb == "SCAN") (void)rllc::scanFromMessage(m, &error);
        if (m.verb == "MAP") (void)rllc::mapFromMessage(m, &error);
        if (handshake.state() == rllc::ServerHandshake::State::WaitingForAuth) {
            const auto outcome = handshake.receive(m);
            fuzzCheck(!outcome.authenticated, "authenticated without the key");
        }
    }
    (void)rllc::base64Decode(bytes);
    return 0;
}
