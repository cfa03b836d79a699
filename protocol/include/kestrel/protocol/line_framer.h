// Splits a TCP byte stream into RLLC lines. Pure: the caller feeds bytes from whatever socket it
// has (Boost.Asio on board, QTcpSocket in the station) and gets complete lines back.
//
// A line whose content exceeds kMaxLineBytes is reported once as TooLong and its bytes are
// discarded up to and including the next '\n'; the stream stays usable. Memory is bounded by
// kMaxLineBytes + the size of one fed chunk.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel::rllc {

class LineFramer {
public:
    struct Event {
        enum class Kind { Line, TooLong };
        Kind kind;
        std::string line;  // for Line: content without "\n" / "\r\n"; for TooLong: empty
    };

    explicit LineFramer(std::size_t max_line_bytes = 4096);

    // Appends `bytes` and pushes every completed event onto `out` (in stream order).
    void feed(std::string_view bytes, std::vector<Event>& out);

    // Bytes of an incomplete line currently buffered.
    std::size_t pending() const { return discarding_ ? 0 : buffer_.size(); }

    void reset();

private:
    std::size_t max_;
    std::string buffer_;
    bool discarding_ = false;
};

}  // namespace kestrel::rllc
