#include "kestrel/server/transport.h"

#include <boost/asio/post.hpp>
#include <boost/asio/ssl/stream.hpp>
#include <boost/asio/write.hpp>
#include <utility>

namespace kestrel::server {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;

void closeSocket(tcp::socket& socket) {
    boost::system::error_code ec;
    socket.shutdown(tcp::socket::shutdown_both, ec);
    socket.close(ec);
}

class PlainTransport final : public Transport {
  public:
    explicit PlainTransport(tcp::socket socket) : socket_(std::move(socket)) {}

    void start(DoneHandler done) override {
        asio::post(socket_.get_executor(),
                   [done = std::move(done)] { done(boost::system::error_code{}); });
    }
    void readSome(asio::mutable_buffer buffer, IoHandler handler) override {
        socket_.async_read_some(buffer, std::move(handler));
    }
    void write(asio::const_buffer buffer, IoHandler handler) override {
        asio::async_write(socket_, buffer, std::move(handler));
    }
    void close() override { closeSocket(socket_); }
    tcp::socket& socket() override { return socket_; }
    bool encrypted() const override { return false; }

  private:
    tcp::socket socket_;
};

class TlsTransport final : public Transport {
  public:
    TlsTransport(tcp::socket socket, std::shared_ptr<asio::ssl::context> context)
        : context_(std::move(context)), stream_(std::move(socket), *context_) {}

    void start(DoneHandler done) override {
        stream_.async_handshake(asio::ssl::stream_base::server, std::move(done));
    }
    void readSome(asio::mutable_buffer buffer, IoHandler handler) override {
        stream_.async_read_some(buffer, std::move(handler));
    }
    void write(asio::const_buffer buffer, IoHandler handler) override {
        asio::async_write(stream_, buffer, std::move(handler));
    }
    void close() override { closeSocket(stream_.next_layer()); }
    tcp::socket& socket() override { return stream_.next_layer(); }
    bool encrypted() const override { return true; }

  private:
    std::shared_ptr<asio::ssl::context> context_;  // before stream_: outlives it
    asio::ssl::stream<tcp::socket> stream_;
};

}  // namespace

std::unique_ptr<Transport> makePlainTransport(tcp::socket socket) {
    return std::make_unique<PlainTransport>(std::move(socket));
}

std::unique_ptr<Transport> makeTlsTransport(tcp::socket socket,
                                            std::shared_ptr<asio::ssl::context> context) {
    return std::make_unique<TlsTransport>(std::move(socket), std::move(context));
}

}  // namespace kestrel::server
