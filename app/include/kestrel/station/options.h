// The station's command line (QCommandLineParser), parsed into a plain struct so the wiring and
// the tests share one definition.
#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace kestrel::station {

struct StationOptions {
    QString connect;          // HOST:PORT, empty = none
    QString key_file;         // with --connect
    bool tls = false;         // --tls (with --connect)
    QString tls_fingerprint;  // --tls-fingerprint: the pinned SHA-256, with --tls
    bool sim = false;         // --sim [SCENARIO]
    QString scenario = QStringLiteral("arena");
    QString onboard;  // --onboard PATH, empty = next to our own binary
    bool smoke_test = false;
    QString language;                      // --lang CODE (en, de, fr); empty = the saved choice
    QString report_log;                    // --report LOG: write the mission report and exit
    QString report_dir;                    // -o DIR, with --report
    QString report_site, report_operator;  // --site, --operator: the PDF's title block
    QString replay_log;                    // --replay LOG: the window on a recorded flight
    std::optional<qint64> replay_session;  // --replay-session N
};

struct ParsedOptions {
    std::optional<StationOptions> options;
    QString error;          // when !options and not help/version
    bool exit_now = false;  // --help or --version printed; exit 0
};

// `arguments` includes the program name (QCoreApplication::arguments()). Prints --help/--version.
ParsedOptions parseOptions(const QStringList& arguments);

// The language the command line asks for (`--lang CODE` or `--lang=CODE`, the last one wins),
// else `saved`; read before parseOptions() so that its --help and errors can be translated.
QString languageForCommandLine(const QStringList& arguments, const QString& saved);

struct HostPort {
    QString host;
    quint16 port = 0;
};
// "host:port" with a port 1..65535; the error names what is wrong.
std::optional<HostPort> parseHostPort(const QString& text, QString* error);

}  // namespace kestrel::station
