// QuitSignals: SIGINT and SIGTERM end kestrel-station cleanly. The handler (async-signal-safe)
// only writes the signal's number into one end of a socketpair; a QSocketNotifier on the other end
// reads it in the GUI thread, says which signal came on stderr and calls QCoreApplication::quit(),
// so main()'s normal shutdown runs: the window's settings are saved and the Station's destructor
// stops the simulator child (SIGTERM, then SIGKILL after its grace). The handlers are installed
// with SA_RESETHAND: a second signal while the station is still shutting down has its default
// effect (the station dies at once; its child still ends, by PR_SET_PDEATHSIG: sim_process.h).
//
// Install it before anything that looks at SIGINT/SIGTERM (SDL installs handlers of its own when
// they are still SIG_DFL: gamepad.cpp also tells it not to). One object per process; its
// destructor puts the previous handlers back. GUI thread only.
#pragma once

#include <QObject>

#include <csignal>

class QSocketNotifier;

namespace kestrel::station {

class QuitSignals : public QObject {
    Q_OBJECT
  public:
    explicit QuitSignals(QObject* parent = nullptr);
    ~QuitSignals() override;

    bool installed() const { return installed_; }
    int received() const { return received_; }  // the last signal seen (0: none)

  signals:
    void quitRequested(int signal);  // just before QCoreApplication::quit()

  private:
    void onReadable();

    int fds_[2] = {-1, -1};  // [0] written by the handler, [1] read here
    QSocketNotifier* notifier_ = nullptr;
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
    bool installed_ = false;
    int received_ = 0;
};

}  // namespace kestrel::station
