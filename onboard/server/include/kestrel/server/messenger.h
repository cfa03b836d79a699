// Messenger: the operator's message log (RLLC `MSG <level> <source> <text>`).
//
// post() logs the message to stderr, keeps it in a bounded backlog (the last `backlog_limit`
// messages, oldest dropped first) and hands it to the sink (the Server broadcasts it to every
// authenticated session). A session that authenticates later gets the backlog replayed; each
// message carries a sequence number (1, 2, ...) so that a session never sees one twice.
//
// Threads: every member is thread-safe. The sink is called with the messenger's lock held, in
// sequence order, so it must only enqueue (e.g. asio::post), never block or call back into the
// Messenger.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "kestrel/protocol/telemetry.h"

namespace kestrel::server {

class Messenger {
  public:
    static constexpr std::size_t kDefaultBacklog = 200;

    struct Entry {
        std::uint64_t seq = 0;
        rllc::LogMessage message;
    };
    using Sink = std::function<void(const Entry&)>;

    explicit Messenger(std::size_t backlog_limit = kDefaultBacklog);

    // `source` must be one word; spaces are replaced by '_' so the MSG line stays well-formed.
    // Line breaks in `text` become spaces. Returns the message's sequence number.
    std::uint64_t post(rllc::Level level, std::string source, std::string text);
    std::uint64_t info(std::string source, std::string text) {
        return post(rllc::Level::Info, std::move(source), std::move(text));
    }
    std::uint64_t warning(std::string source, std::string text) {
        return post(rllc::Level::Warning, std::move(source), std::move(text));
    }
    std::uint64_t error(std::string source, std::string text) {
        return post(rllc::Level::Error, std::move(source), std::move(text));
    }

    void setSink(Sink sink);
    // Further listeners (the black box): called like the sink, after it, on the posting thread.
    void addObserver(Sink observer);

    std::vector<Entry> backlog() const;  // oldest first
    std::uint64_t lastSeq() const;
    std::uint64_t posted() const;  // messages posted in total
    std::size_t backlogLimit() const { return limit_; }

  private:
    const std::size_t limit_;
    mutable std::mutex mutex_;
    std::deque<Entry> backlog_;
    std::uint64_t seq_ = 0;
    Sink sink_;
    std::vector<Sink> observers_;
};

}  // namespace kestrel::server
