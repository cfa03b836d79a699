#include "kestrel/station/quit_signals.h"

#include <QCoreApplication>
#include <QSocketNotifier>

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>

namespace kestrel::station {

namespace {
int g_write_fd = -1;  // the handler's end of the socketpair

void onQuitSignal(int sig) {  // async-signal-safe: write(2) only
    const int saved = errno;
    const unsigned char byte = static_cast<unsigned char>(sig);
    // Non-blocking: a full pipe (signals faster than the event loop) loses nothing that matters.
    [[maybe_unused]] const ssize_t n = ::write(g_write_fd, &byte, 1);
    errno = saved;
}

const char* signalName(int sig) {
    switch (sig) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "a signal";
    }
}
}  // namespace

QuitSignals::QuitSignals(QObject* parent) : QObject(parent) {
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0, fds_) != 0) {
        std::perror("kestrel-station: socketpair for SIGINT/SIGTERM");
        fds_[0] = fds_[1] = -1;
        return;
    }
    g_write_fd = fds_[0];
    notifier_ = new QSocketNotifier(fds_[1], QSocketNotifier::Read, this);
    connect(notifier_, &QSocketNotifier::activated, this, &QuitSignals::onReadable);

    struct sigaction sa {};
    sa.sa_handler = onQuitSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART | SA_RESETHAND;
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
    // A parent (a service manager, a test) may have blocked them; this process wants them.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    installed_ = true;
}

QuitSignals::~QuitSignals() {
    if (installed_) {
        ::sigaction(SIGINT, &old_int_, nullptr);
        ::sigaction(SIGTERM, &old_term_, nullptr);
    }
    g_write_fd = -1;
    for (int fd : fds_) {
        if (fd >= 0) ::close(fd);
    }
}

void QuitSignals::onReadable() {
    unsigned char bytes[16];
    const ssize_t n = ::read(fds_[1], bytes, sizeof bytes);
    if (n <= 0) return;
    received_ = bytes[n - 1];
    std::fprintf(stderr, "kestrel-station: %s: quitting\n", signalName(received_));
    std::fflush(stderr);
    emit quitRequested(received_);
    QCoreApplication::quit();
}

}  // namespace kestrel::station
