// LineTap: an observer of every RLLC line a server Session reads from or writes to its socket —
// the black box records them (protocol/BLACKBOX.md, stream `rllc`). Here, below both, so that the
// recorder implements it without depending on the server.
//
// Contract:
//  - line(): `line` is the line without its '\n'. Direction::In = a complete line read from the
//    client (also during the handshake; a line too long to frame is not a line and is not
//    reported); Direction::Out = a line written completely to the socket (reported after the
//    write finished, so a TEL line dropped for a slow client is never reported — the tap sees
//    exactly what the client received).
//  - Called on the server's I/O thread, in socket order per session and direction. It must not
//    block or throw (the black box's adapter pushes into a bounded queue and returns).
//  - Set with server::Server::setLineTap() before listen(); the tap must outlive the Server's
//  sessions.
#pragma once

#include <cstdint>
#include <string_view>

namespace kestrel::onboard {

class LineTap {
  public:
    enum class Direction { In, Out };

    virtual ~LineTap() = default;
    virtual void line(std::uint64_t session, Direction direction, std::string_view line) = 0;
};

}  // namespace kestrel::onboard
