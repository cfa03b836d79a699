#include "kestrel/server/write_queue.h"

#include <stdexcept>

namespace kestrel::server {

WriteQueue::WriteQueue(std::size_t capacity_bytes) : capacity_(capacity_bytes) {
    if (capacity_ == 0) throw std::invalid_argument("WriteQueue capacity must be > 0");
}

WriteQueue::PushResult WriteQueue::push(std::string bytes, bool droppable) {
    if (bytes.size() + this->bytes() <= capacity_) {
        queued_bytes_ += bytes.size();
        queued_.push_back({std::move(bytes), droppable});
        return PushResult::Queued;
    }
    if (droppable) {
        ++dropped_;
        return PushResult::Dropped;
    }
    // Make room by evicting superseded telemetry, oldest first.
    for (auto it = queued_.begin();
         it != queued_.end() && bytes.size() + this->bytes() > capacity_;) {
        if (it->droppable) {
            queued_bytes_ -= it->bytes.size();
            ++dropped_;
            it = queued_.erase(it);
        } else {
            ++it;
        }
    }
    if (bytes.size() + this->bytes() > capacity_) return PushResult::Overflow;
    queued_bytes_ += bytes.size();
    queued_.push_back({std::move(bytes), false});
    return PushResult::Queued;
}

const std::string& WriteQueue::beginWrite() {
    if (writing_ || queued_.empty()) throw std::logic_error("WriteQueue::beginWrite out of order");
    in_flight_.clear();
    in_flight_.reserve(queued_bytes_);
    in_flight_droppable_ = 0;
    for (auto& e : queued_) {
        in_flight_ += e.bytes;
        if (e.droppable) ++in_flight_droppable_;
    }
    queued_.clear();
    queued_bytes_ = 0;
    writing_ = true;
    return in_flight_;
}

void WriteQueue::endWrite() {
    if (!writing_) throw std::logic_error("WriteQueue::endWrite without beginWrite");
    in_flight_.clear();
    in_flight_droppable_ = 0;
    writing_ = false;
}

}  // namespace kestrel::server
