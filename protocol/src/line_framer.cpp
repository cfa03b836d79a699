// Stream → lines (line_framer.h). Pure byte handling; the socket belongs to the caller.
#include "kestrel/protocol/line_framer.h"

namespace kestrel::rllc {

LineFramer::LineFramer(std::size_t max_line_bytes) : max_(max_line_bytes) {}

void LineFramer::reset() {
    buffer_.clear();
    discarding_ = false;
}

void LineFramer::feed(std::string_view bytes, std::vector<Event>& out) {
    while (!bytes.empty()) {
        const std::size_t nl = bytes.find('\n');
        if (discarding_) {
            // Inside a line already reported as TooLong: drop everything up to its '\n'.
            if (nl == std::string_view::npos) return;
            discarding_ = false;
            bytes.remove_prefix(nl + 1);
            continue;
        }
        buffer_.append(bytes.substr(0, nl));
        if (nl == std::string_view::npos) {
            // The content may hold max_ bytes plus the '\r' of a "\r\n" still to come; anything
            // beyond that can never become a valid line, so report it now and stop buffering.
            const bool over =
                buffer_.size() > max_ + 1 || (buffer_.size() == max_ + 1 && buffer_.back() != '\r');
            if (over) {
                out.push_back({Event::Kind::TooLong, {}});
                buffer_.clear();
                discarding_ = true;
            }
            return;
        }
        std::string line = std::move(buffer_);
        buffer_.clear();
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.size() > max_) {
            out.push_back({Event::Kind::TooLong, {}});
        } else {
            out.push_back({Event::Kind::Line, std::move(line)});
        }
        bytes.remove_prefix(nl + 1);
    }
}

}  // namespace kestrel::rllc
