// Real-time scheduling for the calling thread, where the system permits it.
//
// The control loop sleeps between iterations; on a machine whose cores are busy (other
// processes, the RLLC server's I/O thread serving many clients) its wake-up waits for a core,
// and that wait is the control loop's period jitter (onboard/daemon/FAULTS.md). A SCHED_FIFO
// thread is woken ahead of every normal thread. Only for a thread that sleeps every iteration: a
// real-time thread that never sleeps would starve the others on its core (the kernel's
// real-time throttling leaves them 5 %).
// Threads: affects the calling thread only.
#pragma once

#include <optional>
#include <string>

namespace kestrel::daemon {

// Switches the calling thread to SCHED_FIFO at `priority` (1-99). nullopt on success, else why
// not (e.g. "Operation not permitted": no CAP_SYS_NICE and no RLIMIT_RTPRIO); the thread then
// keeps its scheduling unchanged.
std::optional<std::string> useRealtimeScheduling(int priority);

}  // namespace kestrel::daemon
