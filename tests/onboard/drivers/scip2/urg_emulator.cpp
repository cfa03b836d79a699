#include "urg_emulator.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "kestrel/drivers/scip2/responder.h"

namespace kestrel::drivers::scip2::testing {
namespace {

using namespace std::chrono_literals;

void setNonBlocking(int fd) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

}  // namespace

ScanGeometry UrgEmulator::geometry() {
    ScanGeometry g;
    g.model = "UTM-30LX";
    g.dmin_mm = 23;
    g.dmax_mm = 60000;
    g.ares = 1440;
    g.amin = 0;
    g.amax = 1080;
    g.afrt = 540;
    g.scan_rpm = 60000 / kTurnMs;
    return g;
}

VersionInfo UrgEmulator::version() {
    VersionInfo v;
    v.vendor = "Hokuyo Automatic Co.,Ltd.";
    v.product = "SOKUIKI Sensor TOP-URG UTM-30LX";
    v.firmware = "1.19.3(21/Jun./2011)";
    v.protocol = "SCIP 2.0";
    v.serial = "H0906078";
    return v;
}

UrgEmulator::UrgEmulator(Link link, Options options) : link_(link), options_(options) {
    if (link_ == Link::Tcp) {
        pty_.close();  // not used
        listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        if (listen_fd_ < 0)
            throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
        const int one = 1;
        ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;  // ephemeral
        if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
            ::listen(listen_fd_, 4) != 0)
            throw std::runtime_error(std::string("bind/listen: ") + std::strerror(errno));
        socklen_t len = sizeof a;
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
        setNonBlocking(listen_fd_);
    }
    if (options_.stream_before_qt) {
        stream_.on = true;
        stream_.old = true;
        stream_.command.symbol = "MD";
        stream_.command.is_scan = true;
        stream_.command.encoding = ScanEncoding::Range3;
        stream_.command.scan.start_step = 100;
        stream_.command.scan.end_step = 200;
        stream_.command.scan.cluster_count = 2;
        stream_.next_step0 = nextTurnAfter(origin_);
        laser_ = true;
    }
    thread_ = std::thread([this] { run(); });
}

UrgEmulator::~UrgEmulator() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    closeClient();
    if (listen_fd_ >= 0) ::close(listen_fd_);
    pty_.close();
}

std::string UrgEmulator::endpoint() const {
    if (link_ == Link::Pty) return pty_.slavePath();
    return "tcp:127.0.0.1:" + std::to_string(port_);
}

void UrgEmulator::unplug() {
    if (link_ == Link::Tcp) {
        unplug_client_ = true;
        const auto end = Clock::now() + 2s;
        while (unplug_client_ && Clock::now() < end)
            std::this_thread::sleep_for(1ms);
        return;
    }
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    pty_.close();
}

void UrgEmulator::inject(std::string bytes) {
    std::lock_guard lock(mutex_);
    injected_ += bytes;
}

std::vector<UrgEmulator::Clock::time_point> UrgEmulator::stepZeroTimes() const {
    std::lock_guard lock(mutex_);
    return step0_;
}

std::uint32_t UrgEmulator::timerAt(Clock::time_point t) const {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t - origin_).count();
    return static_cast<std::uint32_t>(options_.timer_start_ms + ms) & 0xFFFFFFu;
}

// Turns start at whole multiples of 25 ms after the origin: step 0 falls on a whole timer ms.
UrgEmulator::Clock::time_point UrgEmulator::nextTurnAfter(Clock::time_point t) const {
    const auto since = std::chrono::duration_cast<std::chrono::milliseconds>(t - origin_).count();
    return origin_ + std::chrono::milliseconds((since / kTurnMs + 1) * kTurnMs);
}

UrgEmulator::Clock::time_point UrgEmulator::sendTimeOf(Clock::time_point step0) const {
    const int end = stream_.command.scan.end_step;
    return step0 +
           std::chrono::microseconds(static_cast<long>(end) * kTurnMs * 1000 / geometry().ares);
}

void UrgEmulator::closeClient() {
    if (client_fd_ >= 0) ::close(client_fd_);
    client_fd_ = -1;
}

void UrgEmulator::send(const std::string& bytes) {
    if (link_ == Link::Pty) {
        pty_.writeAll(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), 1);
        return;
    }
    std::size_t done = 0;
    const auto give_up = Clock::now() + 200ms;
    while (client_fd_ >= 0 && done < bytes.size() && Clock::now() < give_up) {
        const ssize_t n =
            ::send(client_fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
        } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
            return;  // the peer is gone; the read side notices
        } else {
            pollfd p{client_fd_, POLLOUT, 0};
            ::poll(&p, 1, 1);
        }
    }
}

void UrgEmulator::sendScan(Clock::time_point step0) {
    const HostCommand& c = stream_.command;
    Scan s;
    s.command = c.symbol;
    s.encoding = c.encoding;
    s.start_step = c.scan.start_step;
    s.end_step = c.scan.end_step;
    s.cluster_count = c.scan.cluster_count;
    s.scan_interval = c.scan.scan_interval;
    s.remaining_scans = 0;  // continuous
    s.tag = c.tag;
    s.timestamp_ms = timerAt(step0);
    const std::size_t n = s.expectedValues();
    for (std::size_t i = 0; i < n; ++i) {
        const int step = s.start_step + static_cast<int>(i) * s.stepsPerValue();
        s.range_mm.push_back(rangeOfStep(step));
        if (s.encoding == ScanEncoding::RangeIntensity)
            s.intensity.push_back(intensityOfStep(step));
    }
    if (hardware_error.exchange(false)) {
        // "Hardware trouble": the sensor reports the status and stops streaming.
        send(encodeStatusReply(scanEcho(s), "52"));
        stream_.on = false;
        return;
    }
    // Counted before the bytes go out: a test that has seen the scan finds its step-0 time.
    if (stream_.old) {
        ++old_scans_sent;
    } else {
        ++scans_sent;
        std::lock_guard lock(mutex_);
        step0_.push_back(step0);
    }
    send(encodeScanReply(s));
}

void UrgEmulator::handle(const std::string& line) {
    ++commands;
    if (silent) return;
    const CommandParse p = parseHostCommand(line, geometry().amax);
    if (!p.ok) {
        send(encodeStatusReply(line, p.status));
        return;
    }
    const HostCommand& c = p.command;
    const std::string& sym = c.symbol;
    if (sym == "QT") {
        ++quits;
        if (stream_.on) {
            // The scan in progress is finished and sent before the QT reply.
            sendScan(stream_.next_step0);
        }
        stream_.on = false;
        laser_ = false;
        send(encodeStatusReply(line, "00"));
    } else if (sym == "SCIP2.0") {
        send(encodeStatusReply(line, "0E"));
    } else if (sym == "VV") {
        send(encodeVersionReply(version(), c.tag));
    } else if (sym == "PP") {
        send(encodeParametersReply(geometry(), c.tag));
    } else if (sym == "II") {
        SensorState st;
        st.model = "UTM-30LX(Hokuyo Automatic Co.,Ltd.)";
        st.laser = laser_ ? "ON" : "OFF";
        st.motor_speed = "Initial(2400[rpm])";
        st.mode = "Measuring by Normal Mode";
        st.bit_rate = "USB only";
        st.time = "00A2B3";
        st.diagnosis = "Stable 000 no error.";
        send(encodeStateReply(st, c.tag));
    } else if (sym == "BM") {
        send(encodeStatusReply(line, laser_ ? "02" : "00"));
        laser_ = true;
    } else if (c.is_scan && sym[0] == 'M' &&
               (c.encoding != ScanEncoding::RangeIntensity || options_.me_supported)) {
        ++scan_commands;
        laser_ = true;
        send(encodeStatusReply(line, "00"));
        {
            std::lock_guard lock(mutex_);
            step0_.clear();
        }
        stream_.on = true;
        stream_.old = false;
        stream_.command = c;
        stream_.next_step0 = nextTurnAfter(Clock::now());
    } else if (sym == "RS") {
        stream_.on = false;
        send(encodeStatusReply(line, "00"));
    } else {
        send(encodeStatusReply(line, "0E"));
    }
}

void UrgEmulator::run() {
    char buffer[512];
    while (!quit_) {
        if (unplug_client_) {
            closeClient();
            stream_.on = false;
            unplug_client_ = false;
        }
        int fd = -1;
        if (link_ == Link::Pty) {
            fd = pty_.fd();
        } else {
            if (client_fd_ < 0) {
                const int c = ::accept(listen_fd_, nullptr, nullptr);
                if (c >= 0) {
                    setNonBlocking(c);
                    client_fd_ = c;
                    ++connections;
                    line_.clear();
                }
            }
            fd = client_fd_;
        }
        bool readable = false;
        if (fd >= 0) {
            pollfd p{fd, POLLIN, 0};
            const int ready = ::poll(&p, 1, 1);
            slave_open_ = !(p.revents & POLLHUP);
            readable = ready > 0 && (p.revents & POLLIN);
        } else {
            slave_open_ = false;
            ::usleep(1000);
        }
        if (readable) {
            const ssize_t n = link_ == Link::Pty ? pty_.read(buffer, sizeof buffer)
                                                 : ::read(fd, buffer, sizeof buffer);
            if (n > 0) {
                for (ssize_t i = 0; i < n; ++i) {
                    const char ch = buffer[i];
                    if (ch == '\n' || ch == '\r') {
                        if (!line_.empty()) handle(line_);
                        line_.clear();
                    } else {
                        line_ += ch;
                    }
                }
            } else if (link_ == Link::Tcp) {
                closeClient();  // the host closed the connection: the stream ends with it
                stream_.on = false;
            } else {
                ::usleep(1000);  // EIO: the slave side is closed
            }
        } else if (!slave_open_) {
            ::usleep(1000);  // POLLHUP: no slave open right now
        }
        std::string extra;
        {
            std::lock_guard lock(mutex_);
            extra.swap(injected_);
        }
        if (!extra.empty()) send(extra);
        if (!stream_.on) continue;
        const auto now = Clock::now();
        if (now < sendTimeOf(stream_.next_step0)) continue;
        const auto step0 = stream_.next_step0;
        stream_.next_step0 += std::chrono::milliseconds(kTurnMs);
        // The motor keeps turning while the thread is late or nothing is sent: skip the turns
        // whose sending time has passed, as the sensor skips nothing but the host missed them.
        while (sendTimeOf(stream_.next_step0) <= now)
            stream_.next_step0 += std::chrono::milliseconds(kTurnMs);
        if (silent || paused || !slave_open_) continue;
        sendScan(step0);
    }
}

}  // namespace kestrel::drivers::scip2::testing
