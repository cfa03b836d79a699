#include "daemon.h"

#include <set>

#include <pthread.h>
#include <sys/stat.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "kestrel/onboard/clock.h"
#include "kestrel/protocol/key_file.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/component_registry.h"
#include "kestrel/server/log.h"
#include "kestrel/server/messenger.h"
#include "kestrel/server/server.h"
#include "kestrel/server/telemetry_broadcaster.h"
#include "kestrel/server/tls_identity.h"

namespace kestrel::daemon {

namespace asio = boost::asio;
using server::logError;
using server::logInfo;

bool createKeyDirectory(const std::string& path, std::string* error) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (parent.empty()) return true;
    std::filesystem::path current;
    for (const auto& part : parent) {
        current /= part;
        struct stat st {};
        if (::stat(current.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode)) {
                if (error) *error = current.string() + " exists and is not a directory";
                return false;
            }
            continue;
        }
        if (errno != ENOENT || (::mkdir(current.c_str(), 0700) != 0 && errno != EEXIST)) {
            if (error)
                *error =
                    "cannot create directory " + current.string() + ": " + std::strerror(errno);
            return false;
        }
    }
    return true;
}

namespace {
sigset_t stopSignals() {
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    sigaddset(&signals, SIGHUP);  // key rotation: re-read the key file
    return signals;
}
}  // namespace

void blockStopSignals() {
    const sigset_t signals = stopSignals();
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
}

Daemon::Daemon(Options options, BackendFactory backend_factory, std::string version)
    : options_(std::move(options)),
      backend_factory_(std::move(backend_factory)),
      version_(std::move(version)) {}

int Daemon::run() {
    server::setLogThreshold(options_.log_level);

    // 1. The key.
    std::string dir_error;
    if (!createKeyDirectory(options_.key_file, &dir_error)) {
        std::fprintf(stderr, "kestrel-onboard: %s\n", dir_error.c_str());
        return kExitUsage;
    }
    const rllc::KeyFileResult key = rllc::loadKeyFile(options_.key_file, true);
    if (!key.ok) {
        std::fprintf(stderr, "kestrel-onboard: %s\n", key.error.c_str());
        return kExitUsage;
    }
    if (key.created) logInfo("Daemon", "created a new RLLC key in " + options_.key_file);

    // 1b. The TLS identity (--tls): the stations pin its fingerprint, so it is logged.
    std::shared_ptr<asio::ssl::context> tls;
    if (options_.tls) {
        const server::TlsIdentityResult identity =
            server::loadOrCreateTlsIdentity(options_.tls_cert, options_.tls_key, true);
        if (!identity.ok) {
            std::fprintf(stderr, "kestrel-onboard: %s\n", identity.error.c_str());
            return kExitUsage;
        }
        if (identity.created) {
            logInfo("Daemon", "created a self-signed TLS certificate " + options_.tls_cert +
                                  " and key " + options_.tls_key);
        }
        std::string error;
        tls = server::makeServerTlsContext(identity.identity, &error);
        if (!tls) {
            std::fprintf(stderr, "kestrel-onboard: %s\n", error.c_str());
            return kExitUsage;
        }
        logInfo("Daemon", "TLS certificate SHA-256 fingerprint " + identity.identity.fingerprint);
    } else if (options_.allow_plain_remote &&
               !asio::ip::make_address(options_.listen.host).is_loopback()) {
        server::logWarning("Daemon", "--allow-plain-remote: RLLC in plain text on " +
                                         options_.listen.host +
                                         "; anyone on the path can read and inject lines");
    }

    // Signals are received synchronously by the main loop; every thread started below inherits
    // this mask. A vanished client must not kill the daemon with SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    const sigset_t signals = stopSignals();
    blockStopSignals();  // already, by main(); a Daemon run from elsewhere needs it too

    // 2. The parts.
    const onboard::SteadyClock clock;
    asio::io_context io(1);
    server::Messenger messenger;
    server::ComponentRegistry components;
    server::CommandDispatcher dispatcher(components);
    messenger.info("Server", "Start-Up - Starting RLLC Server");
    server::ServerConfig config;
    config.banner = "kestrel-onboard " + version_;
    config.max_sessions = options_.max_clients;
    config.idle_timeout_s = options_.idle_timeout_s;
    server::Server rllc_server(io, config, key.key, dispatcher, messenger);
    if (tls) rllc_server.enableTls(tls);
    messenger.info("Server", "Start-Up - Starting Messenger");

    std::unique_ptr<VehicleBackend> backend = backend_factory_(options_, clock);
    dispatcher.setSimulating(backend->simulating());
    server::TelemetryBroadcaster broadcaster(io, rllc_server, backend->stateSource(), clock,
                                             options_.telemetry_hz);
    components.add("server", [&rllc_server] { return rllc_server.statusReport(); });
    components.add("telemetry", [&broadcaster] { return broadcaster.statusReport(); });
    components.add("messenger", [&messenger] {
        rllc::KeyValues kv;
        kv.set("state", "ok");
        kv.set("rate_hz", "0");
        kv.set("posted", std::to_string(messenger.posted()));
        kv.set("backlog", std::to_string(messenger.backlog().size()));
        return kv;
    });
    backend->attach(dispatcher, components, messenger);
    rllc_server.setLineTap(backend->lineTap());  // the black box records every RLLC line

    // STREAM scan|map on|off: per-session subscriptions to what the backend produces.
    const std::set<std::string> streams = backend->streams();
    dispatcher.registerHandler("STREAM", [&rllc_server, streams](const server::SessionInfo& session,
                                                                 const rllc::Message& m) {
        const std::string& stream = m.args[0];
        const std::string& state = m.args[1];
        if (stream != "scan" && stream != "map") {
            return server::DispatchResult::reply(rllc::makeErr(
                rllc::ErrorCode::Range, "unknown stream '" + stream + "' (scan|map)"));
        }
        if (state != "on" && state != "off") {
            return server::DispatchResult::reply(rllc::makeErr(
                rllc::ErrorCode::Range, "stream state must be on or off, got '" + state + "'"));
        }
        if (state == "on" && streams.count(stream) == 0) {
            return server::DispatchResult::reply(
                rllc::makeErr(rllc::ErrorCode::Unsupported,
                              "this daemon produces no " + stream + " stream (" +
                                  (stream == "map" ? "no SLAM running" : "no LiDAR source") + ")"));
        }
        rllc_server.setStream(session.id, stream, state == "on");
        return server::DispatchResult::reply(rllc::makeOk("STREAM", {stream, state}));
    });
    backend->setPublisher([&rllc_server](const std::string& stream, const rllc::Message& m) {
        rllc_server.broadcastStream(stream, m);
    });
    // Link loss: the backend watches the pilot seat (nobody can sit in it when headless).
    if (!options_.headless) {
        backend->setLinkMonitor([&rllc_server] { return rllc_server.stats().pilot_present; });
    }

    // 3. Listen (not when headless: a mission flown on its own).
    std::string port = "none";
    if (!options_.headless) {
        asio::ip::tcp::endpoint bound;
        try {
            bound = rllc_server.listen(asio::ip::tcp::endpoint(
                asio::ip::make_address(options_.listen.host), options_.listen.port));
        } catch (const std::exception& e) {
            logError("Server", "cannot listen on " + options_.listen.host + ":" +
                                   std::to_string(options_.listen.port) + ": " + e.what());
            return kExitFailure;
        }
        const std::string host = bound.address().is_v6() ? "[" + bound.address().to_string() + "]"
                                                         : bound.address().to_string();
        port = std::to_string(bound.port());
        std::printf("listening %s:%s\n", host.c_str(), port.c_str());
        std::fflush(stdout);
        messenger.info("Server", "Server Started on port " + port);
    } else {
        messenger.info("Server", "Headless: no RLLC server");
    }

    // 4. Run: I/O thread, backend threads, main loop here.
    std::thread io_thread([&io] {
        try {
            io.run();
        } catch (const std::exception& e) {
            logError("Server", std::string("I/O thread stopped by an exception: ") + e.what());
        }
    });
    if (!options_.headless) {
        broadcaster.start();
        messenger.info("Broadcaster", "Broadcaster started on port " + port + " (TEL at " +
                                          rllc::formatNumber(options_.telemetry_hz, 1) + " Hz)");
    }
    backend->start();

    std::string why = "duration reached";
    for (;;) {
        if (options_.duration_s && clock.now() >= *options_.duration_s) break;
        if (const auto done = backend->finished()) {
            why = *done;
            break;
        }
        double wait_s = 0.1;
        if (options_.duration_s) wait_s = std::min(wait_s, *options_.duration_s - clock.now());
        timespec timeout{};
        timeout.tv_nsec = static_cast<long>(std::max(wait_s, 0.001) * 1e9);
        const int sig = sigtimedwait(&signals, nullptr, &timeout);
        if (sig == SIGINT || sig == SIGTERM) {
            why = sig == SIGINT ? "SIGINT" : "SIGTERM";
            break;
        }
        if (sig == SIGHUP) {
            // Key rotation without a restart (RLLC.md §3.2). A file that does not load keeps
            // the current key: a typo must not lock every station out.
            const rllc::KeyFileResult fresh = rllc::loadKeyFile(options_.key_file, false);
            if (fresh.ok) {
                rllc_server.rotateKey(fresh.key, "SIGHUP: re-read " + options_.key_file);
            } else {
                const std::string text =
                    "SIGHUP: the RLLC key was not rotated, the current key stays: " + fresh.error;
                logError("Server", text);
                messenger.error("Server", text);
            }
        }
    }

    // 5. Shut down: the network first (clients see the last MSG, the broadcaster stops reading
    // the state source), then the vehicle backend, whose state nobody reads any more.
    const double ran_s = clock.now();
    messenger.info("Server", "Shutdown - stopping (" + why + ")");
    broadcaster.stop();
    rllc_server.stop();
    // Sessions flush for at most close_linger_s; then the I/O thread has no work left.
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(config.close_linger_s + 1.0);
    while (rllc_server.stats().open_sessions > 0 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    io.stop();
    io_thread.join();
    rllc_server.setLineTap(nullptr);  // the backend (and its tap) goes before the server
    backend->stop();

    const server::ServerStats s = rllc_server.stats();
    std::fprintf(stderr,
                 "kestrel-onboard: summary: ran %.1f s (%s); clients served: %llu "
                 "(connections: %llu, failed handshakes: %llu); TEL lines sent: %llu "
                 "(dropped for slow clients: %llu); commands handled: %llu\n",
                 ran_s, why.c_str(), static_cast<unsigned long long>(s.authenticated),
                 static_cast<unsigned long long>(s.connections),
                 static_cast<unsigned long long>(s.auth_failures),
                 static_cast<unsigned long long>(s.tel_written),
                 static_cast<unsigned long long>(s.tel_dropped),
                 static_cast<unsigned long long>(s.commands));
    const std::string backend_summary = backend->summary();
    if (!backend_summary.empty()) {
        std::fprintf(stderr, "kestrel-onboard: summary: %s\n", backend_summary.c_str());
    }
    int rc = kExitOk;
    if (const auto report = backend->flightReport()) {
        if (options_.headless || options_.mission) {
            std::fputs(report->tableText().c_str(), options_.headless ? stdout : stderr);
        }
        if (options_.report) {
            std::FILE* f = std::fopen(options_.report->c_str(), "w");
            const std::string json = report->toJson();
            if (!f || std::fwrite(json.data(), 1, json.size(), f) != json.size() ||
                std::fclose(f) != 0) {
                logError("Daemon", "cannot write the report to " + *options_.report);
                rc = kExitFailure;
            } else {
                std::fprintf(options_.headless ? stdout : stderr, "report written to %s\n",
                             options_.report->c_str());
            }
        }
        if (options_.mission && !report->completed) rc = kExitFailure;
    }
    return rc;
}

}  // namespace kestrel::daemon
