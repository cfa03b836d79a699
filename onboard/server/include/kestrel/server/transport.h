// Transport: the byte stream under one Session — plain TCP, or TLS over TCP — so that the
// session logic (RLLC handshake, queues, dispatch) exists once for both (SECURITY.md).
//
// Contract: start() runs before any readSome()/write(); at most one readSome() and one write()
// are outstanding at a time (Session guarantees both: one read loop, WriteQueue's one batch).
// write() completes only when the whole buffer is written or on error. close() closes the TCP
// socket at once (no TLS close_notify round trip: a session that closes must not wait for a
// peer that may be hostile or gone); outstanding operations then complete with an error.
//
// Threads: like Session, the server's I/O thread only.
#pragma once

#include <boost/asio/buffer.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/system/error_code.hpp>
#include <cstddef>
#include <functional>
#include <memory>

namespace kestrel::server {

class Transport {
  public:
    using IoHandler = std::function<void(const boost::system::error_code&, std::size_t)>;
    using DoneHandler = std::function<void(const boost::system::error_code&)>;

    virtual ~Transport() = default;

    // Plain TCP: `done` is posted with no error. TLS: the server side of the TLS handshake.
    virtual void start(DoneHandler done) = 0;
    virtual void readSome(boost::asio::mutable_buffer buffer, IoHandler handler) = 0;
    virtual void write(boost::asio::const_buffer buffer, IoHandler handler) = 0;
    virtual void close() = 0;
    // The TCP socket underneath (options, endpoints).
    virtual boost::asio::ip::tcp::socket& socket() = 0;
    virtual bool encrypted() const = 0;
};

std::unique_ptr<Transport> makePlainTransport(boost::asio::ip::tcp::socket socket);
// `context`: a TLS server context (tls_identity.h), kept alive by the transport (a session may
// outlive its Server inside a stopped io_context).
std::unique_ptr<Transport> makeTlsTransport(boost::asio::ip::tcp::socket socket,
                                            std::shared_ptr<boost::asio::ssl::context> context);

}  // namespace kestrel::server
