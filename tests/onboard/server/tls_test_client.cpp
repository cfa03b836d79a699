#include "tls_test_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <openssl/err.h>
#include <openssl/x509.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "kestrel/protocol/message.h"

namespace kestrel::testing {

TlsTestClient::TlsTestClient() : ctx_(SSL_CTX_new(TLS_client_method())) {
    // The test decides about the certificate (fingerprint pin), like the station.
    SSL_CTX_set_verify(ctx_, SSL_VERIFY_NONE, nullptr);
    SSL_CTX_set_min_proto_version(ctx_, TLS1_2_VERSION);
}

TlsTestClient::~TlsTestClient() {
    close();
    SSL_CTX_free(ctx_);
}

void TlsTestClient::close() {
    if (ssl_) {
        SSL_free(ssl_);
        ssl_ = nullptr;
    }
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
}

void TlsTestClient::setTimeout(double timeout_s) {
    timeval tv{};
    tv.tv_sec = static_cast<time_t>(timeout_s);
    tv.tv_usec = static_cast<suseconds_t>((timeout_s - static_cast<double>(tv.tv_sec)) * 1e6);
    if (tv.tv_sec == 0 && tv.tv_usec == 0) tv.tv_usec = 1000;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

bool TlsTestClient::connect(std::uint16_t port, double timeout_s) {
    close();
    eof_ = false;
    buffer_.clear();
    fingerprint_.clear();
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) {
        error_ = std::string("socket: ") + std::strerror(errno);
        return false;
    }
    setTimeout(timeout_s);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        error_ = std::string("connect: ") + std::strerror(errno);
        return false;
    }
    ssl_ = SSL_new(ctx_);
    SSL_set_fd(ssl_, fd_);
    if (SSL_connect(ssl_) != 1) {
        const unsigned long e = ERR_get_error();
        char buf[256] = "the server closed the connection or did not answer";
        if (e != 0) ERR_error_string_n(e, buf, sizeof buf);
        ERR_clear_error();
        error_ = std::string("TLS handshake: ") + buf;
        return false;
    }
    X509* cert = SSL_get1_peer_certificate(ssl_);
    if (cert) {
        unsigned char md[EVP_MAX_MD_SIZE];
        unsigned int n = 0;
        X509_digest(cert, EVP_sha256(), md, &n);
        static constexpr char kHex[] = "0123456789ABCDEF";
        for (unsigned int i = 0; i < n; ++i) {
            if (i > 0) fingerprint_.push_back(':');
            fingerprint_.push_back(kHex[md[i] >> 4]);
            fingerprint_.push_back(kHex[md[i] & 0x0f]);
        }
        X509_free(cert);
    }
    return true;
}

bool TlsTestClient::sendLine(const std::string& line, double timeout_s) {
    if (!ssl_) return false;
    setTimeout(timeout_s);
    const std::string bytes = line + "\n";
    return SSL_write(ssl_, bytes.data(), static_cast<int>(bytes.size())) ==
           static_cast<int>(bytes.size());
}

std::optional<std::string> TlsTestClient::readLine(double timeout_s) {
    for (int reads = 0; reads < 10000; ++reads) {
        const auto nl = buffer_.find('\n');
        if (nl != std::string::npos) {
            std::string line = buffer_.substr(0, nl);
            buffer_.erase(0, nl + 1);
            return line;
        }
        if (!ssl_ || eof_) return std::nullopt;
        setTimeout(timeout_s);
        char buf[4096];
        const int n = SSL_read(ssl_, buf, sizeof buf);
        if (n <= 0) {
            const int err = SSL_get_error(ssl_, n);
            ERR_clear_error();
            // A timeout (EAGAIN) leaves the connection usable; anything else ends it.
            if (!(err == SSL_ERROR_SYSCALL && (errno == EAGAIN || errno == EWOULDBLOCK)) &&
                err != SSL_ERROR_WANT_READ) {
                eof_ = true;
            }
            return std::nullopt;
        }
        buffer_.append(buf, static_cast<std::size_t>(n));
    }
    return std::nullopt;
}

std::optional<std::string> TlsTestClient::readReply(double timeout_s) {
    for (int i = 0; i < 1000; ++i) {
        auto line = readLine(timeout_s);
        if (!line) return line;
        if (line->rfind("TEL ", 0) == 0 || line->rfind("MSG ", 0) == 0) continue;
        return line;
    }
    return std::nullopt;
}

TlsTestClient::Login TlsTestClient::login(const std::string& key, double timeout_s) {
    Login result;
    rllc::ClientHandshake handshake(key);
    for (int i = 0; i < 8; ++i) {
        const auto line = readLine(timeout_s);
        if (!line) {
            result.error = eof_ ? "server closed during the handshake" : "handshake timed out";
            return result;
        }
        const rllc::ParseResult parsed = rllc::parseLine(*line);
        if (!parsed.ok()) {
            result.error = "unparseable line from server: " + *line;
            return result;
        }
        const rllc::ClientHandshake::Step step = handshake.receive(*parsed.message);
        if (step.send && !sendLine(rllc::formatLine(*step.send))) {
            result.error = "could not send AUTH";
            return result;
        }
        if (step.done) {
            result.ok = handshake.state() == rllc::ClientHandshake::State::Authenticated;
            result.role = handshake.role();
            result.error = step.error;
            return result;
        }
    }
    result.error = "no end of the handshake after 8 lines";
    return result;
}

}  // namespace kestrel::testing
