#include "kestrel/server/messenger.h"

#include <stdexcept>

#include "kestrel/server/log.h"

namespace kestrel::server {
namespace {

LogLevel logLevelOf(rllc::Level level) {
    switch (level) {
        case rllc::Level::Info:
            return LogLevel::Info;
        case rllc::Level::Warning:
            return LogLevel::Warning;
        case rllc::Level::Error:
        case rllc::Level::Fatal:
            return LogLevel::Error;
    }
    return LogLevel::Error;
}

}  // namespace

Messenger::Messenger(std::size_t backlog_limit) : limit_(backlog_limit) {
    if (limit_ == 0) throw std::invalid_argument("Messenger backlog must hold at least 1 message");
}

std::uint64_t Messenger::post(rllc::Level level, std::string source, std::string text) {
    for (char& c : source) {
        if (c == ' ' || c == '\t') c = '_';
    }
    if (source.empty()) source = "Daemon";
    for (char& c : text) {
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    }
    if (text.empty()) text = "-";
    log(logLevelOf(level), source, "MSG " + std::string(rllc::toString(level)) + ": " + text);

    std::lock_guard lock(mutex_);
    Entry entry{++seq_, rllc::LogMessage{level, std::move(source), std::move(text)}};
    backlog_.push_back(entry);
    while (backlog_.size() > limit_)
        backlog_.pop_front();
    if (sink_) sink_(entry);
    for (const auto& o : observers_)
        o(entry);
    return entry.seq;
}

void Messenger::addObserver(Sink observer) {
    std::lock_guard lock(mutex_);
    observers_.push_back(std::move(observer));
}

void Messenger::setSink(Sink sink) {
    std::lock_guard lock(mutex_);
    sink_ = std::move(sink);
}

std::vector<Messenger::Entry> Messenger::backlog() const {
    std::lock_guard lock(mutex_);
    return {backlog_.begin(), backlog_.end()};
}

std::uint64_t Messenger::lastSeq() const {
    std::lock_guard lock(mutex_);
    return seq_;
}

std::uint64_t Messenger::posted() const {
    return lastSeq();
}

}  // namespace kestrel::server
