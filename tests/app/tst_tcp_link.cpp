// TcpLink against an in-process RLLC server: login with the right key, refusal of a wrong key
// (reported, retried only at the backoff's pace), reconnect after a server drop. And Backoff.
// Over TLS (SECURITY.md "Transport"): login with the pinned certificate, a wrong or missing pin
// refused before the key's MAC is sent, plain/TLS mismatches failing cleanly, the plain-text
// warning for a non-loopback host.
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <QCryptographicHash>
#include <QSignalSpy>
#include <QSslCertificate>
#include <QSslKey>
#include <QSslSocket>
#include <QTest>

#include "kestrel/station/link/backoff.h"
#include "kestrel/station/link/tcp_link.h"
#include "rllc_test_server.h"

namespace {

// A fresh self-signed P-256 certificate and key, like kestrel-onboard generates (PEM pair).
std::pair<QByteArray, QByteArray> makeSelfSigned() {
    EVP_PKEY* key = EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256");
    X509* cert = X509_new();
    ASN1_INTEGER_set(X509_get_serialNumber(cert), 1);
    X509_gmtime_adj(X509_getm_notBefore(cert), -3600);
    X509_gmtime_adj(X509_getm_notAfter(cert), 3600);
    X509_NAME* name = X509_get_subject_name(cert);
    X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                               reinterpret_cast<const unsigned char*>("kestrel-test"), -1, -1, 0);
    X509_set_issuer_name(cert, name);
    X509_set_pubkey(cert, key);
    X509_sign(cert, key, EVP_sha256());
    BIO* cb = BIO_new(BIO_s_mem());
    BIO* kb = BIO_new(BIO_s_mem());
    PEM_write_bio_X509(cb, cert);
    PEM_write_bio_PrivateKey(kb, key, nullptr, nullptr, 0, nullptr, nullptr);
    char* data = nullptr;
    const long cn = BIO_get_mem_data(cb, &data);
    QByteArray cert_pem(data, static_cast<qsizetype>(cn));
    const long kn = BIO_get_mem_data(kb, &data);
    QByteArray key_pem(data, static_cast<qsizetype>(kn));
    BIO_free(cb);
    BIO_free(kb);
    X509_free(cert);
    EVP_PKEY_free(key);
    return {cert_pem, key_pem};
}

// RLLC inside TLS on 127.0.0.1: greets once the TLS handshake is done, logs in with
// rllc::ServerHandshake, answers PING. Counts AUTH lines to prove a refused pin sent none.
class TlsRllcServer : public QTcpServer {
  public:
    explicit TlsRllcServer(std::string key) : key_(std::move(key)) {
        const auto [cert, pkey] = makeSelfSigned();
        cert_ = QSslCertificate(cert, QSsl::Pem);
        pkey_ = QSslKey(pkey, QSsl::Ec, QSsl::Pem);
        listen(QHostAddress::LocalHost, 0);
    }
    QString fingerprint() const {
        return formatFingerprintForTest(cert_.digest(QCryptographicHash::Sha256));
    }
    int encrypted() const { return encrypted_; }
    int authLines() const { return auth_lines_; }
    int logins() const { return logins_; }

  protected:
    void incomingConnection(qintptr descriptor) override {
        auto* socket = new QSslSocket(this);
        socket->setSocketDescriptor(descriptor);
        socket->setLocalCertificate(cert_);
        socket->setPrivateKey(pkey_);
        socket->setProtocol(QSsl::TlsV1_3OrLater);
        auto session = std::make_shared<Session>(
            Session{socket, kestrel::rllc::ServerHandshake(key_, kestrel::rllc::makeNonce()),
                    kestrel::rllc::LineFramer(kestrel::rllc::kMaxLineBytes)});
        QObject::connect(socket, &QSslSocket::encrypted, socket, [this, session] {
            ++encrypted_;
            for (const auto& m : session->handshake.greeting("kestrel tls test server"))
                send(session->socket, m);
        });
        QObject::connect(socket, &QSslSocket::readyRead, socket,
                         [this, session] { read(*session); });
        QObject::connect(socket, &QSslSocket::disconnected, socket, &QObject::deleteLater);
        socket->startServerEncryption();
    }

  private:
    static QString formatFingerprintForTest(const QByteArray& d) {
        return QString::fromLatin1(d.toHex(':').toUpper());
    }
    struct Session {
        QSslSocket* socket;
        kestrel::rllc::ServerHandshake handshake;
        kestrel::rllc::LineFramer framer;
    };
    static void send(QSslSocket* socket, const kestrel::rllc::Message& m) {
        socket->write(QByteArray::fromStdString(kestrel::rllc::formatLine(m) + "\n"));
    }
    void read(Session& s) {
        std::vector<kestrel::rllc::LineFramer::Event> events;
        s.framer.feed(s.socket->readAll().toStdString(), events);
        for (const auto& e : events) {
            const auto parsed = kestrel::rllc::parseLine(e.line);
            if (!parsed.ok()) continue;
            if (s.handshake.state() != kestrel::rllc::ServerHandshake::State::Authenticated) {
                if (parsed.message->verb == "AUTH") ++auth_lines_;
                const auto outcome = s.handshake.receive(*parsed.message);
                if (outcome.reply) send(s.socket, *outcome.reply);
                if (outcome.authenticated) {
                    ++logins_;
                    send(s.socket, kestrel::rllc::makeOk("pilot"));
                }
                continue;
            }
            if (parsed.message->verb == "PING") {
                send(s.socket, kestrel::rllc::Message{"PONG", parsed.message->args});
            }
        }
    }

    std::string key_;
    QSslCertificate cert_;
    QSslKey pkey_;
    int encrypted_ = 0;
    int auth_lines_ = 0;
    int logins_ = 0;
};

}  // namespace

using namespace kestrel::station;
using State = LinkStatus::State;
using namespace std::chrono_literals;

class TestTcpLink : public QObject {
    Q_OBJECT
  private slots:
    void backoffDoublesToEightSecondsAndResets() {
        Backoff b;
        const long expected[] = {500, 1000, 2000, 4000, 8000, 8000};
        for (long ms : expected)
            QCOMPARE(b.next().count(), ms);
        b.reset();
        QCOMPARE(b.next().count(), 500);
    }

    void rightKeyConnectsAsPilot() {
        RllcTestServer server("secret-key");
        TcpLink link;
        QSignalSpy tel(&link, &Link::telemetryReceived);
        QSignalSpy msg(&link, &Link::messageReceived);
        QSignalSpy sent(&link, &Link::lineSent);
        QSignalSpy received(&link, &Link::lineReceived);
        QVERIFY(!link.send(QStringLiteral("PING")));  // not connected: nothing sent
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("secret-key")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QVERIFY(link.status().role == kestrel::rllc::Role::Pilot);
        QTRY_COMPARE_WITH_TIMEOUT(tel.count(), 1, 5000);
        const auto t = tel.at(0).at(0).value<kestrel::rllc::Telemetry>();
        QCOMPARE(t.yaw, 90.0);
        QCOMPARE(t.battery, 99.0);
        QTRY_COMPARE_WITH_TIMEOUT(msg.count(), 1, 5000);
        QCOMPARE(msg.at(0).at(1).toString(), QStringLiteral("Server"));
        QCOMPARE(msg.at(0).at(2).toString(), QStringLiteral("Server Started"));
        QVERIFY(received.at(0).at(0).toString().startsWith(QStringLiteral("HELLO RLLC/1")));
        QVERIFY(sent.at(0).at(0).toString().startsWith(QStringLiteral("AUTH ")));
        QVERIFY(link.send(QStringLiteral("PING abc")));
        QTRY_VERIFY_WITH_TIMEOUT(
            !received.isEmpty() && received.last().at(0).toString() == QStringLiteral("PONG abc"),
            5000);
        link.close();
        QCOMPARE(link.status().state, State::Disconnected);
    }

    void aStreamLineThatDoesNotDecodeIsReportedAndTheSessionGoesOn() {
        RllcTestServer server("k");
        TcpLink link;
        QSignalSpy tel(&link, &Link::telemetryReceived);
        QSignalSpy scans(&link, &Link::scanReceived);
        QSignalSpy problems(&link, &Link::problem);
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(tel.count(), 1, 5000);
        server.pushAll("TEL t=oops");
        server.pushAll("SCAN 1 0 0 0 0 0 0 0 0.1 not-base64!");
        QTRY_COMPARE_WITH_TIMEOUT(problems.count(), 2, 5000);
        QVERIFY2(problems.at(0).at(0).toString().startsWith(QStringLiteral("bad TEL: ")),
                 qPrintable(problems.at(0).at(0).toString()));
        QVERIFY2(problems.at(1).at(0).toString().startsWith(QStringLiteral("bad SCAN: ")),
                 qPrintable(problems.at(1).at(0).toString()));
        QCOMPARE(tel.count(), 1);  // nothing emitted for the bad lines
        QCOMPARE(scans.count(), 0);
        QCOMPARE(link.status().state, State::Connected);
        link.close();
    }

    void secondClientIsObserver() {
        RllcTestServer server("k");
        TcpLink a, b;
        a.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(a.status().state, State::Connected, 5000);
        b.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(b.status().state, State::Connected, 5000);
        QVERIFY(b.status().role == kestrel::rllc::Role::Observer);
    }

    void wrongKeyFailsWithReasonAndBacksOff() {
        RllcTestServer server("right");
        TcpLink link;
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("wrong")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Failed, 5000);
        const LinkStatus s = link.status();
        QVERIFY(s.auth_failed);
        QVERIFY2(!s.reason.isEmpty(), "the failure names a reason");
        QCOMPARE(s.retry_in_ms, 500);
        QCOMPARE(server.logins(), 0);
        // No tight loop: within the first 300 ms nothing is retried.
        QTest::qWait(300);
        QCOMPARE(server.connections(), 1);
        // The next failure waits longer.
        QTRY_COMPARE_WITH_TIMEOUT(server.connections(), 2, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(
            link.status().state == State::Failed && link.status().retry_in_ms == 1000, 3000);
    }

    void serverDropReconnectsWithBackoff() {
        RllcTestServer server("k");
        TcpLink link;
        QSignalSpy status(&link, &Link::statusChanged);
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        server.dropAll();
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
        QCOMPARE(link.status().retry_in_ms, 500);
        QVERIFY(!link.status().auth_failed);
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QCOMPARE(server.connections(), 2);
        // A successful login reset the backoff: the next drop waits 0.5 s again.
        server.dropAll();
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
        QCOMPARE(link.status().retry_in_ms, 500);
    }

    void refusedConnectionRetries() {
        quint16 port;
        {
            QTcpServer probe;  // a port that nobody listens on once probe is gone
            QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
            port = probe.serverPort();
        }
        TcpLink link;
        link.open({QStringLiteral("127.0.0.1"), port, QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
        QVERIFY(!link.status().reason.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(
            link.status().state == State::Reconnecting && link.status().retry_in_ms == 1000, 3000);
    }

    void fingerprintsParseInTheDaemonsFormatAndLoopbackIsRecognised() {
        const QString daemon_format = QStringLiteral(
            "3D:06:C9:0B:16:84:FF:3B:D3:CE:B7:6E:95:38:EF:5C:2B:16:EE:E8:61:A5:34:"
            "52:EE:06:22:46:22:F1:21:C6");
        const QByteArray bytes = parseFingerprint(daemon_format);
        QCOMPARE(bytes.size(), 32);
        QCOMPARE(formatFingerprint(bytes), daemon_format);
        QCOMPARE(parseFingerprint(daemon_format.toLower().remove(QLatin1Char(':'))), bytes);
        QCOMPARE(parseFingerprint(QStringLiteral("SHA256:") + daemon_format), bytes);
        QVERIFY(parseFingerprint(QStringLiteral("3D:06")).isEmpty());
        QVERIFY(parseFingerprint(daemon_format.left(94) + QStringLiteral("G")).isEmpty());
        QVERIFY(parseFingerprint(QString()).isEmpty());
        for (const char* host : {"127.0.0.1", "127.8.9.10", "::1", "localhost"})
            QVERIFY2(isLoopbackHost(QString::fromLatin1(host)), host);
        for (const char* host : {"0.0.0.0", "10.0.0.7", "192.168.1.20", "fe80::1", "drone.local"})
            QVERIFY2(!isLoopbackHost(QString::fromLatin1(host)), host);
    }

    void plainTextToANonLoopbackHostIsReported() {
        TcpLink link;
        QSignalSpy problems(&link, &Link::problem);
        RllcTestServer server("k");
        link.open({QStringLiteral("127.0.0.1"), server.port(), QStringLiteral("k")});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QCOMPARE(problems.count(), 0);  // loopback: nothing on a network to read it
        // 0.0.0.0 reaches this machine on Linux, yet it is no loopback address: reported.
        link.open({QStringLiteral("0.0.0.0"), server.port(), QStringLiteral("k")});
        QCOMPARE(problems.count(), 1);
        QVERIFY(problems.at(0).at(0).toString().contains(QStringLiteral("plain text")));
        link.close();
    }

    void tlsLoginWithThePinnedCertificate() {
        QVERIFY(QSslSocket::supportsSsl());
        TlsRllcServer server("tls-key");
        TcpLink link;
        QSignalSpy received(&link, &Link::lineReceived);
        link.open({QStringLiteral("127.0.0.1"), server.serverPort(), QStringLiteral("tls-key"),
                   true, server.fingerprint()});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Connected, 5000);
        QVERIFY(link.status().role == kestrel::rllc::Role::Pilot);
        QCOMPARE(server.encrypted(), 1);  // HELLO came inside TLS
        QCOMPARE(server.logins(), 1);
        QVERIFY(link.send(QStringLiteral("PING tls")));
        QTRY_VERIFY_WITH_TIMEOUT(
            !received.isEmpty() && received.last().at(0).toString() == QStringLiteral("PONG tls"),
            5000);
        link.close();
    }

    void aWrongPinIsRefusedBeforeTheKeyIsSent() {
        TlsRllcServer server("tls-key");
        TlsRllcServer other("tls-key");  // another daemon: its fingerprint is the wrong pin
        QVERIFY(server.fingerprint() != other.fingerprint());
        TcpLink link;
        QSignalSpy sent(&link, &Link::lineSent);
        link.open({QStringLiteral("127.0.0.1"), server.serverPort(), QStringLiteral("tls-key"),
                   true, other.fingerprint()});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Failed, 5000);
        const LinkStatus s = link.status();
        QVERIFY2(s.reason.contains(QStringLiteral("not the pinned one")), qPrintable(s.reason));
        QVERIFY2(s.reason.contains(server.fingerprint()), qPrintable(s.reason));
        QVERIFY(!s.auth_failed);  // the server never refused a key: none was sent
        // (The server may not even see its handshake finish: the link hangs up at once.)
        QCOMPARE(server.authLines(), 0);
        QCOMPARE(sent.count(), 0);
        link.close();
    }

    void withoutAPinTheFailureShowsThePresentedFingerprint() {
        TlsRllcServer server("tls-key");
        TcpLink link;
        link.open({QStringLiteral("127.0.0.1"), server.serverPort(), QStringLiteral("tls-key"),
                   true, QString()});
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Failed, 5000);
        QVERIFY2(link.status().reason.contains(server.fingerprint()),
                 qPrintable(link.status().reason));
        QCOMPARE(server.authLines(), 0);
        link.close();
    }

    void tlsAndPlainMismatchesFailCleanly() {
        {
            RllcTestServer plain("k");  // TLS link, plain server: its HELLO is no ServerHello
            TcpLink link;
            link.open({QStringLiteral("127.0.0.1"), plain.port(), QStringLiteral("k"), true,
                       QString(64, QLatin1Char('a'))});
            QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
            QVERIFY2(link.status().reason.startsWith(QStringLiteral("TLS: ")),
                     qPrintable(link.status().reason));
            QCOMPARE(plain.logins(), 0);
            link.close();
        }
        {
            TlsRllcServer tls("k");  // plain link, TLS server: nothing readable ever arrives
            TcpLinkConfig config;
            config.login_timeout = std::chrono::milliseconds(800);
            TcpLink link(nullptr, config);
            QSignalSpy received(&link, &Link::lineReceived);
            link.open({QStringLiteral("127.0.0.1"), tls.serverPort(), QStringLiteral("k")});
            QTRY_COMPARE_WITH_TIMEOUT(link.status().state, State::Reconnecting, 5000);
            QCOMPARE(received.count(), 0);
            QCOMPARE(tls.logins(), 0);
            link.close();
        }
    }
};

QTEST_MAIN(TestTcpLink)
#include "tst_tcp_link.moc"
