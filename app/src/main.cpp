// kestrel-station: the ground station. See --help and README.md.
#include <QApplication>
#include <QSettings>

#include <cstdio>
#include <optional>

#include "kestrel/protocol/key_file.h"
#include "kestrel/station/logs/replay_command.h"
#include "kestrel/station/logs/report_command.h"
#include "kestrel/station/options.h"
#include "kestrel/station/quit_signals.h"
#include "kestrel/station/smoke_test.h"
#include "kestrel/station/station.h"
#include "kestrel/station/translations.h"

using namespace kestrel::station;

int main(int argc, char** argv) {
    // A report is written without a window: on a machine without a display, Qt must not try one.
    if (reportNeedsOffscreen(argc, argv)) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Kestrel"));
    QApplication::setApplicationName(QStringLiteral("kestrel-station"));
    QApplication::setApplicationVersion(QStringLiteral(KESTREL_VERSION));

    // The command line's own texts (--help, errors) in the chosen language: --lang if given,
    // else the language saved from the last session. An unknown code is reported by
    // parseOptions below; until then English stays.
    std::optional<ParsedOptions> parsed_opt;
    {
        Translations early;
        early.setLanguage(languageForCommandLine(
            QApplication::arguments(),
            QSettings().value(QStringLiteral("ui/language"), QStringLiteral("en")).toString()));
        parsed_opt = parseOptions(QApplication::arguments());
    }  // the window installs its own translators
    const ParsedOptions& parsed = *parsed_opt;
    if (parsed.exit_now) return 0;
    if (!parsed.options) {
        std::fprintf(stderr, "kestrel-station: %s (see --help)\n", qPrintable(parsed.error));
        return 2;
    }
    const StationOptions& o = *parsed.options;
    if (!o.report_log.isEmpty()) {
        ReportOptions report;
        report.site = o.report_site;
        report.operator_name = o.report_operator;
        return runReportCommand(o.report_log, o.report_dir, report);
    }
    if (!o.replay_log.isEmpty()) return runReplay(o.replay_log, o.replay_session, o.language);

    // SIGINT/SIGTERM quit through the event loop, so the shutdown below runs (the simulator
    // child is stopped). Before the Station: its gamepad's SDL must find the handlers taken.
    QuitSignals quit_signals;
    Station station;
    if (!o.language.isEmpty()) station.window().setLanguage(o.language);
    station.window().show();

    std::unique_ptr<SmokeTest> smoke;
    if (o.smoke_test) {
        smoke = std::make_unique<SmokeTest>(station.link());
        // Queued: a failure reported before exec() starts must still end the event loop.
        QObject::connect(
            smoke.get(), &SmokeTest::done, &app,
            [](bool ok, const QString& line) {
                std::fprintf(ok ? stdout : stderr, "%s\n", qPrintable(line));
                std::fflush(ok ? stdout : stderr);
                QCoreApplication::exit(ok ? 0 : 1);
            },
            Qt::QueuedConnection);
        QObject::connect(&station, &Station::simFailed, smoke.get(), &SmokeTest::fail);
    }

    if (o.sim) {
        SimConfig sim;
        sim.onboard_path = o.onboard.isEmpty() ? SimProcess::defaultOnboardPath() : o.onboard;
        sim.scenario = o.scenario;
        station.startSim(sim);
    } else if (!o.connect.isEmpty()) {
        QString error;
        const auto hp = parseHostPort(o.connect, &error);  // validated by parseOptions
        const kestrel::rllc::KeyFileResult key =
            kestrel::rllc::loadKeyFile(o.key_file.toStdString(), false);
        if (!key.ok) {
            std::fprintf(stderr, "kestrel-station: %s\n", key.error.c_str());
            if (o.smoke_test) std::fprintf(stderr, "smoke-test: failed: %s\n", key.error.c_str());
            return o.smoke_test ? 1 : 2;
        }
        QSettings().setValue(QStringLiteral("connect/address"), o.connect);
        QSettings().setValue(QStringLiteral("connect/keyFile"), o.key_file);
        QSettings().setValue(QStringLiteral("connect/tls"), o.tls);
        QSettings().setValue(QStringLiteral("connect/tlsFingerprint"), o.tls_fingerprint);
        station.connectTo(Endpoint{hp->host, hp->port, QString::fromStdString(key.key), o.tls,
                                   o.tls_fingerprint});
    }
    return QApplication::exec();
}
