// The daemon's TLS identity: a self-signed certificate and its private key, kept in two files,
// and the TLS server context made from them (SECURITY.md "Transport").
//
// Stations authenticate the daemon by pinning the certificate's SHA-256 fingerprint (like ssh's
// known_hosts), so the certificate needs no CA; its fingerprint is what the operator compares.
// Key: ECDSA P-256 (every TLS stack has it; Qt's QSslSocket included). The private key file obeys
// the RLLC key file's rules: mode 0600, refused when group or other may access it.
// Pure functions of their arguments and the files; no threads.
#pragma once

#include <boost/asio/ssl/context.hpp>
#include <memory>
#include <optional>
#include <string>

namespace kestrel::server {

struct TlsIdentity {
    std::string certificate_pem;
    std::string private_key_pem;
    std::string fingerprint;  // SHA-256 of the DER certificate: 32 uppercase hex pairs, ':'-joined
};

struct TlsIdentityResult {
    bool ok = false;
    bool created = false;  // both files were missing and have just been generated
    TlsIdentity identity;
    std::string error;  // precise, naming the file, when !ok
};

// Loads the certificate and key from their files. When both are missing and
// `create_if_missing`, generates a fresh P-256 key and a self-signed certificate (subject
// CN=`common_name`, valid for 10 years) and writes both with mode 0600, atomically. One file
// without the other is an error (the stations pinned the certificate: never replace it
// silently). A key that does not match the certificate is an error.
TlsIdentityResult loadOrCreateTlsIdentity(const std::string& certificate_path,
                                          const std::string& key_path, bool create_if_missing,
                                          const std::string& common_name = "kestrel-onboard");

// The SHA-256 fingerprint of a PEM certificate ("AB:CD:..."); nullopt with `error` set.
std::optional<std::string> certificateFingerprint(const std::string& certificate_pem,
                                                  std::string* error);

// A TLS 1.3-only server context holding `identity`; nullptr with `error` set when OpenSSL
// refuses the certificate or key.
std::shared_ptr<boost::asio::ssl::context> makeServerTlsContext(const TlsIdentity& identity,
                                                                std::string* error);

}  // namespace kestrel::server
