// Daemon: kestrel-onboard's wiring. run() does, in order:
//   1. loads (or creates) the key file — refused key → message on stderr, exit code 2;
//   2. builds the messenger, components, dispatcher, server, vehicle backend and broadcaster;
//   3. listens, prints `listening ADDR:PORT` on stdout (flushed), posts the start-up MSGs;
//   4. runs the io_context on its own I/O thread while the main thread runs the daemon's main
//      loop: it waits for SIGINT/SIGTERM or the end of --duration;
//   5. shuts down cleanly (broadcaster, sessions, I/O thread, then the backend) and prints a
//      summary on stderr.
// Threads: construct and run() on the main thread. run() blocks SIGINT/SIGTERM in every thread
// and receives them synchronously (sigtimedwait), so no signal handler touches daemon state.
// A thread started before that (a backend built by main(): the simulator's SLAM worker) would
// not block them: one sent while the main thread is not in sigtimedwait (a second SIGTERM during
// shutdown) would be taken there and kill the daemon before its black box is closed. So main()
// calls blockStopSignals() before it builds anything.
#pragma once

#include <string>

#include "options.h"
#include "vehicle_backend.h"

namespace kestrel::daemon {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // could not run (bind failed, ...)
inline constexpr int kExitUsage = 2;    // bad options or a refused key file

class Daemon {
  public:
    Daemon(Options options, BackendFactory backend_factory, std::string version);

    // Blocks until shutdown; returns the process exit code.
    int run();

  private:
    Options options_;
    BackendFactory backend_factory_;
    std::string version_;
};

// Blocks SIGINT, SIGTERM and SIGHUP (the signals run() waits for) in the calling thread; every
// thread it starts afterwards inherits the mask.
void blockStopSignals();

// Creates the missing directories of `path`'s parent with mode 0700 (existing ones are left
// alone). Returns false with `error` set on failure.
bool createKeyDirectory(const std::string& path, std::string* error);

}  // namespace kestrel::daemon
