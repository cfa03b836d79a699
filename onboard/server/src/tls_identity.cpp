// TLS identity files and context (tls_identity.h). OpenSSL 3 API.
#include "kestrel/server/tls_identity.h"

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>

#include <sys/stat.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "kestrel/protocol/key_file.h"

namespace kestrel::server {
namespace {

constexpr std::size_t kMaxPemBytes = 64 * 1024;
constexpr long kValiditySeconds = 10L * 365 * 24 * 3600;

std::string quote(const std::string& path) {
    return "'" + path + "'";
}

std::string opensslError() {
    const unsigned long e = ERR_get_error();
    ERR_clear_error();
    if (e == 0) return "unknown OpenSSL error";
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    return buf;
}

struct BioFree {
    void operator()(BIO* b) const { BIO_free(b); }
};
struct X509Free {
    void operator()(X509* x) const { X509_free(x); }
};
struct PkeyFree {
    void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Cert = std::unique_ptr<X509, X509Free>;
using Pkey = std::unique_ptr<EVP_PKEY, PkeyFree>;

std::string bioText(BIO* bio) {
    char* data = nullptr;
    const long n = BIO_get_mem_data(bio, &data);
    return n > 0 ? std::string(data, static_cast<std::size_t>(n)) : std::string();
}

Cert parseCertificate(const std::string& pem) {
    Bio bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
    if (!bio) return nullptr;
    return Cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
}

Pkey parseKey(const std::string& pem) {
    Bio bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
    if (!bio) return nullptr;
    return Pkey(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
}

bool exists(const std::string& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 || errno != ENOENT;
}

// A fresh P-256 key and a self-signed certificate for it, both as PEM.
bool generate(const std::string& common_name, std::string* cert_pem, std::string* key_pem,
              std::string* error) {
    Pkey key(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"));
    Cert cert(X509_new());
    if (!key || !cert) {
        *error = "cannot generate a TLS key: " + opensslError();
        return false;
    }
    unsigned char serial[16];
    if (RAND_bytes(serial, sizeof serial) != 1) {
        *error = "cannot draw a certificate serial number: " + opensslError();
        return false;
    }
    serial[0] &= 0x7f;  // a positive INTEGER
    BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
    const bool serial_ok = bn && BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert.get()));
    BN_free(bn);
    X509_NAME* name = X509_get_subject_name(cert.get());
    const bool ok =
        serial_ok && X509_set_version(cert.get(), 2) == 1 &&
        X509_gmtime_adj(X509_getm_notBefore(cert.get()), -3600) != nullptr &&
        X509_gmtime_adj(X509_getm_notAfter(cert.get()), kValiditySeconds) != nullptr &&
        X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(common_name.c_str()), -1,
                                   -1, 0) == 1 &&
        X509_set_issuer_name(cert.get(), name) == 1 &&
        X509_set_pubkey(cert.get(), key.get()) == 1 &&
        X509_sign(cert.get(), key.get(), EVP_sha256()) > 0;
    if (!ok) {
        *error = "cannot make the self-signed TLS certificate: " + opensslError();
        return false;
    }
    Bio cert_bio(BIO_new(BIO_s_mem()));
    Bio key_bio(BIO_new(BIO_s_mem()));
    if (!cert_bio || !key_bio || PEM_write_bio_X509(cert_bio.get(), cert.get()) != 1 ||
        PEM_write_bio_PrivateKey(key_bio.get(), key.get(), nullptr, nullptr, 0, nullptr, nullptr) !=
            1) {
        *error = "cannot encode the TLS certificate or key: " + opensslError();
        return false;
    }
    *cert_pem = bioText(cert_bio.get());
    *key_pem = bioText(key_bio.get());
    return true;
}

bool readCertificateFile(const std::string& path, std::string* pem, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = "cannot open TLS certificate " + quote(path) + ": " + std::strerror(errno);
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    *pem = text.str();
    if (pem->size() > kMaxPemBytes) {
        *error = "TLS certificate " + quote(path) + " is larger than " +
                 std::to_string(kMaxPemBytes) + " bytes";
        return false;
    }
    return true;
}

}  // namespace

std::optional<std::string> certificateFingerprint(const std::string& certificate_pem,
                                                  std::string* error) {
    const Cert cert = parseCertificate(certificate_pem);
    if (!cert) {
        if (error) *error = "not a PEM certificate: " + opensslError();
        return std::nullopt;
    }
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    if (X509_digest(cert.get(), EVP_sha256(), md, &n) != 1) {
        if (error) *error = "cannot hash the certificate: " + opensslError();
        return std::nullopt;
    }
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (unsigned int i = 0; i < n; ++i) {
        if (i > 0) out.push_back(':');
        out.push_back(kHex[md[i] >> 4]);
        out.push_back(kHex[md[i] & 0x0f]);
    }
    return out;
}

TlsIdentityResult loadOrCreateTlsIdentity(const std::string& certificate_path,
                                          const std::string& key_path, bool create_if_missing,
                                          const std::string& common_name) {
    TlsIdentityResult r;
    const bool have_cert = exists(certificate_path);
    const bool have_key = exists(key_path);
    if (!have_cert && !have_key && create_if_missing) {
        std::string cert_pem;
        std::string key_pem;
        if (!generate(common_name, &cert_pem, &key_pem, &r.error)) return r;
        // The key first: a certificate on disk without its key would block the next start.
        const rllc::KeyFileResult key = rllc::createPrivateFile(key_path, key_pem);
        if (!key.ok) {
            r.error = "TLS key: " + key.error;
            return r;
        }
        const rllc::KeyFileResult cert = rllc::createPrivateFile(certificate_path, cert_pem);
        if (!cert.ok) {
            std::remove(key_path.c_str());
            r.error = "TLS certificate: " + cert.error;
            return r;
        }
        r.created = true;
    } else if (have_cert != have_key) {
        r.error = have_cert ? "TLS certificate " + quote(certificate_path) +
                                  " exists but its key " + quote(key_path) + " does not"
                            : "TLS key " + quote(key_path) + " exists but its certificate " +
                                  quote(certificate_path) + " does not";
        r.error +=
            "; restore the missing file, or delete both to generate a new identity (every "
            "station must then pin the new fingerprint)";
        return r;
    }

    if (!readCertificateFile(certificate_path, &r.identity.certificate_pem, &r.error)) return r;
    const rllc::KeyFileResult key = rllc::loadPrivateFile(key_path, kMaxPemBytes);
    if (!key.ok) {
        r.error = "TLS key: " + key.error;
        return r;
    }
    r.identity.private_key_pem = key.key;
    const Cert cert = parseCertificate(r.identity.certificate_pem);
    if (!cert) {
        r.error = "TLS certificate " + quote(certificate_path) + " is not a PEM certificate";
        ERR_clear_error();
        return r;
    }
    const Pkey pkey = parseKey(r.identity.private_key_pem);
    if (!pkey) {
        r.error = "TLS key " + quote(key_path) + " is not an unencrypted PEM private key";
        ERR_clear_error();
        return r;
    }
    if (X509_check_private_key(cert.get(), pkey.get()) != 1) {
        r.error = "TLS key " + quote(key_path) + " does not belong to the certificate " +
                  quote(certificate_path);
        ERR_clear_error();
        return r;
    }
    std::string error;
    const auto fingerprint = certificateFingerprint(r.identity.certificate_pem, &error);
    if (!fingerprint) {
        r.error = "TLS certificate " + quote(certificate_path) + ": " + error;
        return r;
    }
    r.identity.fingerprint = *fingerprint;
    r.ok = true;
    return r;
}

std::shared_ptr<boost::asio::ssl::context> makeServerTlsContext(const TlsIdentity& identity,
                                                                std::string* error) {
    namespace ssl = boost::asio::ssl;
    auto context = std::make_shared<ssl::context>(ssl::context::tls_server);
    // TLS 1.3 only: its cipher suites all have forward secrecy and AEAD; the station (Qt 6 with
    // OpenSSL 3) speaks it, so there is no older client to accommodate.
    if (SSL_CTX_set_min_proto_version(context->native_handle(), TLS1_3_VERSION) != 1) {
        if (error) *error = "cannot require TLS 1.3: " + opensslError();
        return nullptr;
    }
    boost::system::error_code ec;
    context->set_options(ssl::context::default_workarounds | ssl::context::no_compression, ec);
    if (!ec) {
        context->use_certificate_chain(
            boost::asio::buffer(identity.certificate_pem.data(), identity.certificate_pem.size()),
            ec);
    }
    if (!ec) {
        context->use_private_key(
            boost::asio::buffer(identity.private_key_pem.data(), identity.private_key_pem.size()),
            ssl::context::pem, ec);
    }
    if (ec) {
        if (error) *error = "OpenSSL refused the TLS identity: " + ec.message();
        return nullptr;
    }
    return context;
}

}  // namespace kestrel::server
