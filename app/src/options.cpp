#include "kestrel/station/options.h"
#include "kestrel/station/link/tcp_link.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <cstdio>

namespace kestrel::station {

std::optional<HostPort> parseHostPort(const QString& text, QString* error) {
    const qsizetype colon = text.lastIndexOf(QLatin1Char(':'));
    if (colon <= 0) {
        *error = QCoreApplication::translate("options", "'%1' is not HOST:PORT").arg(text);
        return std::nullopt;
    }
    bool ok = false;
    const uint port = text.mid(colon + 1).toUInt(&ok);
    if (!ok || port == 0 || port > 65535) {
        *error = QCoreApplication::translate("options", "'%1' has no port in 1..65535").arg(text);
        return std::nullopt;
    }
    return HostPort{text.left(colon), static_cast<quint16>(port)};
}

QString languageForCommandLine(const QStringList& arguments, const QString& saved) {
    QString code = saved;
    for (qsizetype i = 1; i < arguments.size(); ++i) {
        const QString& a = arguments.at(i);
        if (a.startsWith(QLatin1String("--lang=")))
            code = a.mid(7);
        else if (a == QLatin1String("--lang") && i + 1 < arguments.size())
            code = arguments.at(++i);
    }
    return code;
}

ParsedOptions parseOptions(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "options", "Kestrel ground station: talks RLLC to kestrel-onboard."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    const QCommandLineOption connect(
        QStringLiteral("connect"),
        QCoreApplication::translate("options", "Connect to a running kestrel-onboard."),
        QStringLiteral("HOST:PORT"));
    const QCommandLineOption key_file(
        QStringLiteral("key-file"),
        QCoreApplication::translate("options", "The RLLC key file (with --connect)."),
        QStringLiteral("F"));
    const QCommandLineOption tls(
        QStringLiteral("tls"),
        QCoreApplication::translate("options",
                                    "Connect over TLS (kestrel-onboard --tls); needs "
                                    "--tls-fingerprint."));
    const QCommandLineOption tls_fingerprint(
        QStringLiteral("tls-fingerprint"),
        QCoreApplication::translate("options",
                                    "The SHA-256 fingerprint of the daemon's certificate to pin "
                                    "(the daemon logs it at start), with --tls."),
        QStringLiteral("HEX"));
    const QCommandLineOption sim(
        QStringLiteral("sim"), QCoreApplication::translate(
                                   "options",
                                   "Start kestrel-onboard --sim as a child on a free loopback port "
                                   "with a fresh key and connect to it. Optional argument: the "
                                   "scenario (default arena), e.g. --sim=arena or --sim arena."));
    const QCommandLineOption onboard(
        QStringLiteral("onboard"),
        QCoreApplication::translate("options",
                                    "The kestrel-onboard binary for --sim (default: next to this "
                                    "program)."),
        QStringLiteral("PATH"));
    const QCommandLineOption smoke(
        QStringLiteral("smoke-test"),
        QCoreApplication::translate("options",
                                    "Connect, wait for the first TEL (20 s at most), print the "
                                    "result and exit: 0 on success, 1 with the reason."));
    const QCommandLineOption lang(
        QStringLiteral("lang"),
        QCoreApplication::translate("options",
                                    "User interface language: en, de or fr (default: the last "
                                    "one chosen in the Language menu, else en)."),
        QStringLiteral("CODE"));
    const QCommandLineOption report(
        QStringLiteral("report"),
        QCoreApplication::translate("options",
                                    "Write the mission report of a black-box flight log (figures "
                                    "as PNG, report.pdf, summary.txt/.json) into the folder given "
                                    "by -o, then exit. Needs no display."),
        QStringLiteral("LOG"));
    const QCommandLineOption output(
        QStringList{QStringLiteral("o"), QStringLiteral("output")},
        QCoreApplication::translate("options", "The folder for --report."), QStringLiteral("DIR"));
    const QCommandLineOption site(
        QStringLiteral("site"),
        QCoreApplication::translate("options",
                                    "With --report: the site named in the PDF's title block."),
        QStringLiteral("TEXT"));
    const QCommandLineOption operator_name(
        QStringLiteral("operator"),
        QCoreApplication::translate("options",
                                    "With --report: the operator named in the PDF's title block."),
        QStringLiteral("NAME"));
    const QCommandLineOption replay(
        QStringLiteral("replay"),
        QCoreApplication::translate("options",
                                    "Replay a black-box flight log in the station's window "
                                    "(timeline at the bottom; nothing is sent to a vehicle)."),
        QStringLiteral("LOG"));
    const QCommandLineOption replay_session(
        QStringLiteral("replay-session"),
        QCoreApplication::translate("options",
                                    "With --replay: the daemon session to replay (default: the "
                                    "first pilot)."),
        QStringLiteral("N"));
    parser.addOptions({connect, key_file, tls, tls_fingerprint, sim, onboard, smoke, lang, report,
                       output, site, operator_name, replay, replay_session});

    // QCommandLineParser has no optional option values: accept `--sim=SCENARIO`, and take a
    // following word that is not an option as the scenario (`--sim arena`).
    QStringList args;
    QString scenario;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments.at(i);
        if (a.startsWith(QLatin1String("--sim="))) {
            scenario = a.mid(6);
            args << QStringLiteral("--sim");
        } else if (a == QLatin1String("--sim") && i + 1 < arguments.size() &&
                   !arguments.at(i + 1).startsWith(QLatin1Char('-'))) {
            scenario = arguments.at(++i);
            args << a;
        } else {
            args << a;
        }
    }

    ParsedOptions result;
    if (!parser.parse(args)) {
        result.error = parser.errorText();
        return result;
    }
    if (parser.isSet(help)) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        result.exit_now = true;
        return result;
    }
    if (parser.isSet(version)) {
        parser.showVersion();  // exits
    }
    if (!parser.positionalArguments().isEmpty()) {
        result.error = QCoreApplication::translate("options", "unexpected argument '%1'")
                           .arg(parser.positionalArguments().first());
        return result;
    }
    StationOptions o;
    o.connect = parser.value(connect);
    o.key_file = parser.value(key_file);
    o.tls = parser.isSet(tls);
    o.tls_fingerprint = parser.value(tls_fingerprint);
    o.sim = parser.isSet(sim);
    if (!scenario.isEmpty()) o.scenario = scenario;
    o.onboard = parser.value(onboard);
    o.smoke_test = parser.isSet(smoke);
    o.language = parser.value(lang);
    o.report_log = parser.value(report);
    o.report_dir = parser.value(output);
    if (!o.report_log.isEmpty() && o.report_dir.isEmpty()) {
        result.error = QCoreApplication::translate("options", "--report needs -o DIR");
        return result;
    }
    o.replay_log = parser.value(replay);
    if (parser.isSet(replay_session)) {
        bool ok = false;
        const qint64 n = parser.value(replay_session).toLongLong(&ok);
        if (!ok || n < 0 || o.replay_log.isEmpty()) {
            result.error = QCoreApplication::translate(
                "options", "--replay-session needs --replay and a session number");
            return result;
        }
        o.replay_session = n;
    }
    if (!o.replay_log.isEmpty() && (o.sim || !o.connect.isEmpty() || !o.report_log.isEmpty())) {
        result.error = QCoreApplication::translate(
            "options", "--replay excludes --sim, --connect and --report");
        return result;
    }
    o.report_site = parser.value(site);
    o.report_operator = parser.value(operator_name);
    if (o.report_log.isEmpty() && (parser.isSet(site) || parser.isSet(operator_name))) {
        result.error = QCoreApplication::translate(
            "options", "--site and --operator are only used with --report");
        return result;
    }
    if (o.report_log.isEmpty() && !o.report_dir.isEmpty()) {
        result.error = QCoreApplication::translate("options", "-o is only used with --report");
        return result;
    }
    if (parser.isSet(lang) &&
        !QStringList{QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("fr")}.contains(
            o.language)) {
        result.error = QCoreApplication::translate("options",
                                                   "--lang: unknown language '%1' "
                                                   "(available: en, de, fr)")
                           .arg(o.language);
        return result;
    }
    if (o.sim && !o.connect.isEmpty()) {
        result.error =
            QCoreApplication::translate("options", "--sim and --connect exclude each other");
        return result;
    }
    if (!o.connect.isEmpty()) {
        QString error;
        if (!parseHostPort(o.connect, &error)) {
            result.error = QStringLiteral("--connect: ") + error;
            return result;
        }
        if (o.key_file.isEmpty()) {
            result.error = QCoreApplication::translate("options", "--connect needs --key-file");
            return result;
        }
    }
    if ((o.tls || parser.isSet(tls_fingerprint)) && o.connect.isEmpty()) {
        result.error =
            QCoreApplication::translate("options", "--tls and --tls-fingerprint need --connect");
        return result;
    }
    if (o.tls != parser.isSet(tls_fingerprint)) {
        result.error = QCoreApplication::translate(
            "options", "--tls and --tls-fingerprint go together (the certificate is pinned)");
        return result;
    }
    if (o.tls && parseFingerprint(o.tls_fingerprint).isEmpty()) {
        result.error = QCoreApplication::translate("options",
                                                   "--tls-fingerprint '%1': expected 64 hex digits "
                                                   "(pairs may be separated by ':')")
                           .arg(o.tls_fingerprint);
        return result;
    }
    if (o.smoke_test && !o.sim && o.connect.isEmpty()) {
        result.error =
            QCoreApplication::translate("options", "--smoke-test needs --sim or --connect");
        return result;
    }
    result.options = o;
    return result;
}

}  // namespace kestrel::station
