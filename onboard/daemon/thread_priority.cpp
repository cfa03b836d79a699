#include "thread_priority.h"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace kestrel::daemon {

std::optional<std::string> useRealtimeScheduling(int priority) {
    if (priority < sched_get_priority_min(SCHED_FIFO) ||
        priority > sched_get_priority_max(SCHED_FIFO))
        return "priority " + std::to_string(priority) + " outside SCHED_FIFO's range";
    sched_param param{};
    param.sched_priority = priority;
    if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); err != 0)
        return std::string(std::strerror(err));
    return std::nullopt;
}

}  // namespace kestrel::daemon
