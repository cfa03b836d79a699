#include "kestrel/station/pilot/device_feed.h"

#include <algorithm>
#include <vector>

#include "kestrel/protocol/message.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/link/command_sender.h"

namespace kestrel::station {

namespace {

const QString kStatus = QStringLiteral("STATUS");

QString fromWire(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString textOf(const rllc::KeyValues& kv, std::string_view key) {
    const auto v = kv.get(key);
    return v ? statText(fromWire(*v)) : QString();
}

std::optional<qint64> countOf(const rllc::KeyValues& kv, std::string_view key) {
    const auto v = kv.get(key);
    if (!v) return std::nullopt;
    bool ok = false;
    const qint64 n = fromWire(*v).toLongLong(&ok);
    return ok && n >= 0 ? std::optional<qint64>(n) : std::nullopt;
}

// The panel's row order: the daemon's sensors as an engineer lists them, then any new kind.
int rank(const QString& component) {
    if (component == QLatin1String("lidar")) return 0;
    if (component == QLatin1String("imu")) return 1;
    if (component == QLatin1String("sonar")) return 2;
    return 3;
}

bool isOkStatus(const QString& line) {
    return verbOf(line) == QLatin1String("OK") &&
           line.section(QLatin1Char(' '), 1, 1).toUpper() == kStatus;
}

}  // namespace

QString statText(const QString& value) {
    if (value == QLatin1String("-")) return {};
    QString text = value;
    return text.replace(QLatin1Char('_'), QLatin1Char(' '));
}

std::optional<StatReport> parseStat(const QString& line) {
    const rllc::ParseResult parsed = rllc::parseLine(line.toStdString());
    if (!parsed.ok() || parsed.message->verb != "STAT" || parsed.message->args.empty())
        return std::nullopt;
    std::string error;
    const auto kv = rllc::parseKeyValues(parsed.message->args, 1, &error);
    if (!kv) return std::nullopt;

    StatReport report;
    report.component = fromWire(parsed.message->args.front());
    if (report.component == QLatin1String("actuator")) {
        report.kind = StatReport::Kind::Actuator;
        report.actuator.state = textOf(*kv, "state");
        report.actuator.name = textOf(*kv, "name");
        report.actuator.detail = textOf(*kv, "detail");
        return report;
    }
    // A component with a driver and a link is a device even if this station does not know its
    // name yet; the daemon's other components (server, slam, safety, …) have neither.
    const bool device = rank(report.component) < 3 || (kv->get("driver") && kv->get("link"));
    if (!device) return report;  // Kind::Other
    report.kind = StatReport::Kind::Device;
    widgets::DeviceInfo& d = report.device;
    d.component = report.component;
    d.state = textOf(*kv, "state");
    d.link = textOf(*kv, "link");
    d.driver = textOf(*kv, "driver");
    d.endpoint = textOf(*kv, "endpoint");
    d.model = textOf(*kv, "model");
    d.firmware = textOf(*kv, "firmware");
    d.serial = textOf(*kv, "serial");
    d.rate_hz = kv->number("rate_hz");
    d.samples = countOf(*kv, "samples");
    d.errors = countOf(*kv, "errors");
    d.last = textOf(*kv, "last");
    d.last_error = textOf(*kv, "last_error");
    return report;
}

DeviceFeed::DeviceFeed(Link& link, CommandSender& sender, widgets::DeviceTableModel& model,
                       DeviceFeedConfig config, QObject* parent)
    : QObject(parent), link_(link), model_(model), config_(std::move(config)) {
    elapsed_.start();
    timer_.setInterval(config_.poll_interval_ms);
    connect(&timer_, &QTimer::timeout, this, &DeviceFeed::tick);
    connect(&link_, &Link::statusChanged, this, &DeviceFeed::onStatus);
    connect(&link_, &Link::lineSent, this, &DeviceFeed::onSent);
    connect(&link_, &Link::lineReceived, this, &DeviceFeed::onReceived);
    // ERR carries no verb: the sender's pairing says which command it answers.
    connect(&sender, &CommandSender::refused, this, &DeviceFeed::onRefused);
    connect(&sender, &CommandSender::noReply, this, &DeviceFeed::onNoReply);
    onStatus(link_.status());
}

qint64 DeviceFeed::now() const {
    return config_.clock ? config_.clock() : elapsed_.elapsed();
}

bool DeviceFeed::connected() const {
    return link_.status().live();  // a replay answers no STATUS: nothing to poll
}

bool DeviceFeed::polling() const {
    return active_ && connected() && !refused_;
}

bool DeviceFeed::isOwnTraffic(const QString& line) const {
    return last_line_own_ && line == last_own_line_;
}

void DeviceFeed::setActive(bool active) {
    if (active == active_) return;
    active_ = active;
    updateTimer();
    if (active_) tick();  // at once: the panel was just opened
}

void DeviceFeed::updateTimer() {
    if (active_ && connected()) {
        if (!timer_.isActive()) timer_.start();
    } else {
        timer_.stop();
    }
}

void DeviceFeed::tick() {
    updateFreshness();
    if (!polling()) return;
    // One poll at a time: on a slow link they would pile up, and the answer is what matters.
    if (std::any_of(pending_.begin(), pending_.end(), [](const Pending& p) { return p.own; }))
        return;
    sending_ = true;
    link_.send(kStatus);
    sending_ = false;
}

void DeviceFeed::onStatus(const LinkStatus& status) {
    if (status.state == LinkStatus::State::Connected) {
        if (!connected_ms_) {  // a new session (ROLE pushes repeat Connected)
            connected_ms_ = now();
            last_reply_ms_.reset();
            refused_ = false;
            model_.setNote(QString());
        }
    } else {
        // Unanswered commands get no reply after the connection ended (CommandSender too).
        connected_ms_.reset();
        last_reply_ms_.reset();
        pending_.clear();
        batch_devices_.clear();
        batch_actuator_.reset();
    }
    updateTimer();
    if (connected() && active_) {
        tick();
    } else {
        updateFreshness();
    }
}

void DeviceFeed::onSent(const QString& line) {
    last_line_own_ = false;
    if (!connected() || verbOf(line) != kStatus) return;
    const bool full = line.trimmed().compare(kStatus, Qt::CaseInsensitive) == 0;
    pending_.push_back({sending_, full});
    last_line_own_ = sending_;
    last_own_line_ = line;
}

void DeviceFeed::onReceived(const QString& line) {
    last_line_own_ = false;
    const QString verb = verbOf(line);
    if (verb == QLatin1String("STAT")) {
        const std::optional<StatReport> report = parseStat(line);
        if (!report) {
            // Shown in the console (not marked as ours): a malformed line is worth seeing.
            ++ignored_;
            return;
        }
        if (report->kind == StatReport::Kind::Device)
            batch_devices_[report->component] = report->device;
        if (report->kind == StatReport::Kind::Actuator) batch_actuator_ = report->actuator;
        if (pending_.empty()) {
            commit(false);  // unsolicited: an update of that component only
            return;
        }
        last_line_own_ = pending_.front().own;
    } else if (isOkStatus(line)) {
        if (pending_.empty()) return;
        const Pending answered = pending_.front();
        pending_.pop_front();
        last_line_own_ = answered.own;
        commit(answered.full);
    } else {
        return;
    }
    last_own_line_ = line;
}

void DeviceFeed::onRefused(const QString& command, const QString& code, const QString& reason) {
    if (verbOf(command) != kStatus || pending_.empty()) return;
    const Pending answered = pending_.front();
    pending_.pop_front();
    batch_devices_.clear();
    batch_actuator_.reset();
    if (!answered.own) return;  // the operator's STATUS x: their answer, in the console
    refused_ = true;
    updateTimer();
    model_.setNote(tr("the vehicle refused STATUS (%1: %2); not asked again until the next "
                      "connection")
                       .arg(code, reason));
}

void DeviceFeed::onNoReply(const QString& command) {
    // The sender drops its queue before this feed sees the status change (it connected first),
    // in the same order: the oldest STATUS it names is the oldest one pending here.
    last_line_own_ = false;
    if (verbOf(command) != kStatus || pending_.empty()) return;
    last_line_own_ = pending_.front().own;
    last_own_line_ = command;
    pending_.pop_front();
}

void DeviceFeed::commit(bool full) {
    if (full) {
        devices_ = std::move(batch_devices_);
        actuator_ = batch_actuator_;
    } else {
        for (auto& [component, device] : batch_devices_)
            devices_[component] = device;
        if (batch_actuator_) actuator_ = batch_actuator_;
    }
    batch_devices_.clear();
    batch_actuator_.reset();

    std::vector<widgets::DeviceInfo> rows;
    rows.reserve(devices_.size());
    for (const auto& [component, device] : devices_)
        rows.push_back(device);
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return rank(a.component) < rank(b.component);  // the map already sorted by name
    });
    model_.setDevices(std::move(rows), now());
    model_.setActuator(actuator_);
    if (connected()) last_reply_ms_ = now();
    updateFreshness();
}

void DeviceFeed::updateFreshness() {
    using F = widgets::DeviceFreshness;
    if (!connected()) {
        model_.setFreshness(F::Disconnected);
        return;
    }
    const qint64 t = now();
    if (last_reply_ms_) {
        const qint64 age = t - *last_reply_ms_;
        model_.setFreshness(age > config_.stale_after_ms ? F::Stale : F::Live, age);
        return;
    }
    const qint64 waited = connected_ms_ ? t - *connected_ms_ : 0;
    model_.setFreshness(waited > config_.stale_after_ms ? F::Stale : F::Waiting, waited);
}

}  // namespace kestrel::station
