// WriteQueue: the bounded outgoing byte queue of one session. Pure (no socket): the Session
// pushes formatted lines and moves batches to the socket with beginWrite()/endWrite().
//
// Why: a slow or dead client must never stall the daemon or other clients, and must not make the
// daemon's memory grow without bound. Policy when a line does not fit in `capacity_bytes`:
//   - a droppable line (TEL: the next one supersedes it) is dropped;
//   - any other line first evicts queued droppable lines, oldest first (never the batch being
//     written); if it still does not fit, push() returns Overflow and the caller closes the
//     session.
// The capacity counts the queued bytes and the batch in flight.
//
// Threads: not thread-safe; owned by one session on the I/O thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace kestrel::server {

class WriteQueue {
  public:
    static constexpr std::size_t kDefaultCapacityBytes = 512 * 1024;

    enum class PushResult { Queued, Dropped, Overflow };

    explicit WriteQueue(std::size_t capacity_bytes = kDefaultCapacityBytes);

    // `bytes` is a complete line including its '\n'.
    PushResult push(std::string bytes, bool droppable);

    // Moves every queued line into one batch and returns it; valid until endWrite().
    // Precondition: !writing() && hasQueued().
    const std::string& beginWrite();
    // The batch has been written completely.
    void endWrite();

    bool writing() const { return writing_; }
    bool hasQueued() const { return !queued_.empty(); }
    bool idle() const { return !writing_ && queued_.empty(); }

    std::size_t bytes() const { return queued_bytes_ + in_flight_.size(); }
    std::size_t capacity() const { return capacity_; }
    std::uint64_t droppedLines() const { return dropped_; }
    // Droppable (TEL) lines in the batch being written.
    std::size_t inFlightDroppable() const { return in_flight_droppable_; }

  private:
    struct Entry {
        std::string bytes;
        bool droppable;
    };
    std::size_t capacity_;
    std::deque<Entry> queued_;
    std::size_t queued_bytes_ = 0;
    std::string in_flight_;
    std::size_t in_flight_droppable_ = 0;
    bool writing_ = false;
    std::uint64_t dropped_ = 0;
};

}  // namespace kestrel::server
