// Inspector ▸ Compare inspections (issue 8 §5), offscreen: the diff tool's JSON read back and its
// command line (the manual initial alignment passed through); the window's refusals, a failing,
// a garbled and a cancelled comparison against scripted stand-ins for kestrel-tool (the previous
// state kept, the reason shown); and, with kestrel-tool built, the real comparison of the
// scenario pair of tests/onboard/cloud (crate A moved 2.5 m, crate B removed, crate C unchanged),
// automatic and from a rough manual guess 45° away: exactly those changes in the table, the view
// labelling exactly the changed points by kind (moved for crate A's two places), the legend
// naming the kinds, a marker on each cluster's centre, a selected cluster framed and its marker
// highlighted, the export read back.
#include <QAction>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <numbers>
#include <set>

#include "kestrel/station/inspector/compare_result.h"
#include "kestrel/station/inspector/compare_window.h"
#include "kestrel/station/inspector/inspector_window.h"
#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/colour_legend.h"
#include "recording_link.h"
#include "short_flight_log.h"

#ifdef KESTREL_TOOL_PATH
#include <Eigen/Geometry>

#include "box_sampler.h"
#endif

using namespace kestrel;
using namespace kestrel::station;

namespace {

const QByteArray kJson =
    "{\"transform\": [0.99875, 0.0499792, 0, -0.309, -0.0499792, 0.99875, 0, -0.185, 0, 0, 1, "
    "0.001, 0, 0, 0, 1], \"fitness_m2\": 0.00041, \"converged\": true, \"appeared_points\": 812, "
    "\"disappeared_points\": 1700, \"clusters\": [{\"kind\": \"disappeared\", \"points\": 900, "
    "\"centroid\": [2.000, 2.000, 0.600], \"size\": [1.000, 1.000, 1.000], \"min\": [1.500, "
    "1.500, 0.000], \"max\": [2.500, 2.500, 1.000]}, {\"kind\": \"appeared\", \"points\": 800, "
    "\"centroid\": [2.000, -0.500, 0.600], \"size\": [1.000, 1.000, 1.000], \"min\": [1.500, "
    "-1.000, 0.000], \"max\": [2.500, 0.000, 1.000]}], \"moves\": [{\"from\": 0, \"to\": 1, "
    "\"shift\": [0.000, -2.500, 0.000]}]}\n";

// A shell script standing in for kestrel-tool: records its arguments in DIR/args.txt, then runs
// `body`.
QString writeDouble(const QString& dir, const QString& body) {
    const QString path = dir + QStringLiteral("/tool.sh");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    f.write(QStringLiteral("#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done > '%1/args.txt'\n%2\n")
                .arg(dir, body)
                .toUtf8());
    f.close();
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    return path;
}

bool writeXyz(const QString& path, const std::vector<ComparePoint>& pts) {
    std::string error;
    return widgets::writeCloud(path.toStdString(), widgets::CloudFormat::Xyz, pts, &error);
}

const std::vector<ComparePoint> kSmall = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// diff's --json for two logs: a cabinet gone, a crate appeared, and a wall only B looked at.
const QByteArray kLogsJson =
    "{\"transform\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], \"fitness_m2\": 0.0002, "
    "\"converged\": true, \"appeared_points\": 3, \"disappeared_points\": 2, "
    "\"visibility_checked\": true, \"not_observed_points\": 4, \"same_surface_points\": 10, "
    "\"clusters\": [{\"kind\": \"not_observed\", \"points\": 4, \"centroid\": [5.0, 3.0, 1.0], "
    "\"size\": [0.1, 1.0, 1.0], \"min\": [4.95, 2.5, 0.5], \"max\": [5.05, 3.5, 1.5]}, "
    "{\"kind\": \"appeared\", \"points\": 3, \"centroid\": [2.0, -1.0, 0.5], \"size\": [0.2, "
    "0.2, 0.2], \"min\": [1.9, -1.1, 0.4], \"max\": [2.1, -0.9, 0.6]}, {\"kind\": "
    "\"disappeared\", \"points\": 2, \"centroid\": [-1.0, 2.0, 1.0], \"size\": [0.2, 0.2, 0.2], "
    "\"min\": [-1.1, 1.9, 0.9], \"max\": [-0.9, 2.1, 1.1]}], \"moves\": []}\n";

}  // namespace

class TestCompare : public QObject {
    Q_OBJECT
  private slots:
    void readsTheToolsJson();
    void refusesMalformedJson();
    void argumentsAndGeometry();
    void openedFromTheInspectorMenu();
    void nudgesTheManualGuessFromTheView();
    void windowRefusesMissingInputs();
    void loadsCloudsOffTheGuiThread();
    void failedGarbledAndCancelledRunsKeepTheState();
    void flightLogsAreComparedWithWhatEachFlightSaw();
#ifdef KESTREL_TOOL_PATH
    void scenarioPairAutomatic();
    void scenarioPairFromAManualGuess();
#endif
};

void TestCompare::readsTheToolsJson() {
    QString error;
    const auto r = parseDiffJson(kJson, &error);
    QVERIFY2(r, qPrintable(error));
    QCOMPARE(r->appeared_points, 812);
    QCOMPARE(r->disappeared_points, 1700);
    QVERIFY(r->converged);
    QCOMPARE(r->fitness_m2, 0.00041);
    // Without alignment (diff --no-align) the tool writes fitness null: read as not measured.
    QByteArray unaligned = kJson;
    unaligned.replace("\"fitness_m2\": 0.00041", "\"fitness_m2\": null");
    const auto u = parseDiffJson(unaligned, &error);
    QVERIFY2(u, qPrintable(error));
    QVERIFY(std::isnan(u->fitness_m2));
    QVERIFY(std::abs(r->yawDeg() - (-2.8648)) < 1e-3);
    QCOMPARE(r->translation().x(), -0.309);
    QCOMPARE(r->b_to_a(2, 3), 0.001);
    QCOMPARE(r->clusters.size(), 2u);
    QCOMPARE(r->clusters[0].kind, CompareCluster::Kind::Disappeared);
    QCOMPARE(r->clusters[0].points, 900);
    QCOMPARE(r->clusters[1].kind, CompareCluster::Kind::Appeared);
    QCOMPARE(r->clusters[1].centroid.y(), -0.5);
    QCOMPARE(r->clusters[1].min.y(), -1.0);
    QCOMPARE(r->clusters[1].size.z(), 1.0);
    QCOMPARE(r->moves.size(), 1u);
    QCOMPARE(r->moves[0].from, 0);
    QCOMPARE(r->moves[0].to, 1);
    QCOMPARE(r->moves[0].shift.y(), -2.5);
    QCOMPARE(r->moveOf(1), &r->moves[0]);

    CompareResult unpaired = *r;
    unpaired.moves.clear();
    QCOMPARE(unpaired.moveOf(1), nullptr);

    const QList<QByteArray> rows = clustersCsv(*r).trimmed().split('\n');
    QCOMPARE(rows.size(), 3);
    QCOMPARE(rows[0], QByteArray("number,kind,points,centre_x,centre_y,centre_z,size_x,size_y,"
                                 "size_z,min_x,min_y,min_z,max_x,max_y,max_z,moved_with,moved_m"));
    QCOMPARE(rows[2], QByteArray("2,appeared,800,2.000,-0.500,0.600,1.000,1.000,1.000,1.500,"
                                 "-1.000,0.000,2.500,0.000,1.000,1,2.500"));
    QVERIFY(clustersCsv(unpaired).trimmed().split('\n')[1].endsWith("1.000,,"));
}

void TestCompare::refusesMalformedJson() {
    QString error;
    QVERIFY(!parseDiffJson("kestrel-tool diff: oops", &error));
    QVERIFY2(error.contains(QLatin1String("not a JSON object")), qPrintable(error));
    QByteArray short_transform = kJson;
    short_transform.replace("0, 0, 0, 1]", "0, 0, 1]");
    QVERIFY(!parseDiffJson(short_transform, &error));
    QVERIFY2(error.contains(QLatin1String("16 numbers")), qPrintable(error));
    QByteArray kind = kJson;
    kind.replace("\"appeared\", \"points\"", "\"moved\", \"points\"");
    QVERIFY(!parseDiffJson(kind, &error));
    QVERIFY2(error.contains(QLatin1String("'moved'")), qPrintable(error));
    QByteArray count = kJson;
    count.replace("\"points\": 800", "\"points\": -3");
    QVERIFY(!parseDiffJson(count, &error));
    QVERIFY2(error.contains(QLatin1String("'points'")), qPrintable(error));
    QByteArray centroid = kJson;
    centroid.replace("[2.000, -0.500, 0.600]", "[2.000, -0.500]");
    QVERIFY(!parseDiffJson(centroid, &error));
    QVERIFY2(error.contains(QLatin1String("'centroid'")), qPrintable(error));
    QByteArray move = kJson;
    move.replace("\"from\": 0, \"to\": 1", "\"from\": 1, \"to\": 0");
    QVERIFY(!parseDiffJson(move, &error));
    QVERIFY2(error.contains(QLatin1String("move 1 -> 0")), qPrintable(error));
    move = kJson;
    move.replace("\"to\": 1", "\"to\": 2");
    QVERIFY(!parseDiffJson(move, &error));
    QVERIFY2(error.contains(QLatin1String("move 0 -> 2")), qPrintable(error));
}

void TestCompare::argumentsAndGeometry() {
    CompareRequest req;
    req.a = QStringLiteral("/d/a.ply");
    req.b = QStringLiteral("/d/b.pcd");
    req.threshold_m = 0.15;
    QStringList args = diffArguments(req, QStringLiteral("/out"));
    QCOMPARE(args.mid(0, 3), (QStringList{"diff", "/d/a.ply", "/d/b.pcd"}));
    QCOMPARE(args.at(args.indexOf("--threshold") + 1), QStringLiteral("0.15"));
    QVERIFY(args.contains("/out/differences.ply") && args.contains("/out/differences.pcd"));
    QCOMPARE(args.at(args.indexOf("--appeared") + 1), QStringLiteral("/out/appeared.pcd"));
    QCOMPARE(args.at(args.indexOf("--disappeared") + 1), QStringLiteral("/out/disappeared.pcd"));
    QVERIFY(args.contains("--json") && args.contains("--progress"));
    QVERIFY(!args.contains("--init"));
    req.init = CompareRequest::Init{1.5, -2, 0.25, -30};
    args = diffArguments(req, QStringLiteral("/out"));
    QCOMPARE(args.at(args.indexOf("--init") + 1), QStringLiteral("1.5,-2,0.25,-30"));

    // The manual guess: turn by yaw, then shift (as the tool's --init).
    const Eigen::Matrix4d m = manualTransform({1, 2, 0.5, 90});
    const auto moved = transformed({{1, 0, 0}}, m);
    QVERIFY(std::abs(moved[0][0] - 1) < 1e-6 && std::abs(moved[0][1] - 3) < 1e-6 &&
            std::abs(moved[0][2] - 0.5) < 1e-6);

    CompareCluster c;
    c.min = {0, 0, 0};
    c.max = {1, 1, 1};
    const auto in = pointsInCluster({{0.5f, 0.5f, 0.5f}, {1.05f, 0, 0}, {2, 2, 2}}, c, 0.1);
    QCOMPARE(in.size(), 2u);
}

// Inspector ▸ Compare inspections… makes one window (a top-level one, owned by the inspector) and
// shows it again on the next use, with what it held.
void TestCompare::openedFromTheInspectorMenu() {
    RecordingLink link;
    InspectorWindow inspector(link);
    QVERIFY(inspector.menu()->actions().contains(inspector.compareAction()));
    QVERIFY(!inspector.compareWindow());
    inspector.compareAction()->trigger();
    CompareWindow* w = inspector.compareWindow();
    QVERIFY(w);
    QVERIFY(w->isVisible());
    QVERIFY(w->isWindow());
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.xyz"));
    QVERIFY(writeXyz(a, kSmall));
    QString error;
    QVERIFY2(w->loadReference(a, &error), qPrintable(error));
    w->close();
    inspector.compareAction()->trigger();
    QCOMPARE(inspector.compareWindow(), w);
    QVERIFY(w->isVisible());
    QCOMPARE(w->request().a, a);
}

// With manual alignment on, keys on the view move the guess: along the screen laid on the ground
// (plan view: screen up = +x, screen right = -y), in height, and in yaw; Shift ×10. Automatic:
// the keys are the view's own.
void TestCompare::nudgesTheManualGuessFromTheView() {
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.xyz"));
    QVERIFY(writeXyz(a, kSmall));
    CompareWindow w;
    QString error;
    QVERIFY(w.loadReference(a, &error) && w.loadNew(a, &error));
    w.view()->setCameraPreset(widgets::CameraPreset::Plan);
    QTest::keyClick(w.view(), Qt::Key_Up);
    QCOMPARE(w.manualInit().x, 0.0);  // automatic: not a nudge
    w.setManualAlignment(true);
    QTest::keyClick(w.view(), Qt::Key_Up);
    QTest::keyClick(w.view(), Qt::Key_Right, Qt::ShiftModifier);
    QTest::keyClick(w.view(), Qt::Key_PageUp);
    QTest::keyClick(w.view(), Qt::Key_BracketLeft);
    QTest::keyClick(w.view(), Qt::Key_BracketLeft);
    QTest::keyClick(w.view(), Qt::Key_BracketRight, Qt::ShiftModifier);
    const CompareRequest::Init i = w.manualInit();
    QVERIFY2(std::abs(i.x - 0.05) < 1e-9, qPrintable(QString::number(i.x)));
    QVERIFY2(std::abs(i.y + 0.5) < 1e-9, qPrintable(QString::number(i.y)));
    QVERIFY2(std::abs(i.z - 0.05) < 1e-9, qPrintable(QString::number(i.z)));
    QVERIFY2(std::abs(i.yaw_deg + 8) < 1e-9, qPrintable(QString::number(i.yaw_deg)));
    // Side view (looking along +y): screen up is vertical, so Up moves B away along +y.
    w.view()->setCameraPreset(widgets::CameraPreset::Side);
    QTest::keyClick(w.view(), Qt::Key_Up);
    QVERIFY2(std::abs(w.manualInit().y + 0.45) < 1e-9,
             qPrintable(QString::number(w.manualInit().y)));
}

void TestCompare::windowRefusesMissingInputs() {
    QTemporaryDir dir;
    CompareWindow w;
    QString error;
    QVERIFY(!w.run(&error));
    QVERIFY2(error.contains(QLatin1String("first")), qPrintable(error));
    QVERIFY(!w.runButton()->isEnabled());
    const QString missing = dir.filePath(QStringLiteral("nowhere.ply"));
    QVERIFY(!w.loadReference(missing, &error));
    QVERIFY2(error.startsWith(missing), qPrintable(error));
    QCOMPARE(w.view()->pointCount(), 0u);
    QStringList written;
    QVERIFY(!w.exportDifferences(dir.filePath(QStringLiteral("d.ply")), &written, &error));
    QVERIFY2(error.contains(QLatin1String("No comparison")), qPrintable(error));
    QVERIFY(!w.exportButton()->isEnabled());

    // Loaded: the view previews A (cloud layer) and B (overlay); Run becomes possible.
    const QString a = dir.filePath(QStringLiteral("a.xyz"));
    QVERIFY(writeXyz(a, kSmall));
    QVERIFY2(w.loadReference(a, &error), qPrintable(error));
    QVERIFY(!w.runButton()->isEnabled());
    QVERIFY2(w.loadNew(a, &error), qPrintable(error));
    QCOMPARE(w.view()->pointCount(), kSmall.size());
    QVERIFY(w.runButton()->isEnabled());
    QVERIFY(!w.loadNew(missing, &error));  // a failed load keeps the loaded B
    QCOMPARE(w.request().b, a);
}

void TestCompare::loadsCloudsOffTheGuiThread() {
    QTemporaryDir dir;
    CompareWindow w;
    const QString a = dir.filePath(QStringLiteral("a.xyz"));
    QVERIFY(writeXyz(a, kSmall));
    QSignalSpy ended(&w, &CompareWindow::loadEnded);
    w.startLoad(true, a);
    QVERIFY(w.loading());
    QVERIFY2(w.statusLabel()->text().contains(QLatin1String("Loading")),
             qPrintable(w.statusLabel()->text()));
    QString error;
    QVERIFY(!w.run(&error));  // nothing to run yet, and A still loads
    QVERIFY(ended.wait(10000));
    QCOMPARE(ended.last().at(0).toBool(), true);
    QCOMPARE(ended.last().at(1).toBool(), true);
    QCOMPARE(w.view()->pointCount(), kSmall.size());
    QCOMPARE(w.request().a, a);
    w.startLoad(false, a);
    QVERIFY(!w.runButton()->isEnabled());  // Run waits for the load
    QVERIFY(ended.wait(10000));
    QCOMPARE(ended.last().at(0).toBool(), false);
    QVERIFY(!w.loading());
    QVERIFY(w.runButton()->isEnabled());
    // A file that cannot be read: the reason in the status, in red; B kept.
    const QString missing = dir.filePath(QStringLiteral("gone.pcd"));
    w.startLoad(false, missing);
    QVERIFY(ended.wait(10000));
    QCOMPARE(ended.last().at(1).toBool(), false);
    QVERIFY2(ended.last().at(2).toString().startsWith(missing),
             qPrintable(ended.last().at(2).toString()));
    QVERIFY(w.statusLabel()->text().startsWith(missing));
    QVERIFY(w.statusLabel()->styleSheet().contains(QLatin1String("color")));
    QCOMPARE(w.request().b, a);
    // A synchronous load of the same side supersedes one still running: no signal for it.
    const int count = ended.count();
    w.startLoad(true, missing);
    QVERIFY(w.loadReference(a, &error));
    QVERIFY(!w.loading());
    QTest::qWait(300);
    QCOMPARE(ended.count(), count);
    QCOMPARE(w.request().a, a);
}

void TestCompare::failedGarbledAndCancelledRunsKeepTheState() {
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.xyz"));
    QVERIFY(writeXyz(a, kSmall));
    CompareWindow w;
    QString error;
    QVERIFY(w.loadReference(a, &error) && w.loadNew(a, &error));
    w.setManualAlignment(true);
    w.setManualInit({0.5, -1.25, 0.1, 12.5});
    w.setThreshold(0.2);
    QSignalSpy ended(&w, &CompareWindow::runEnded);

    // The tool fails: its stderr's last line is shown, the manual guess went on its command line.
    w.setToolPath(writeDouble(
        dir.path(), QStringLiteral("echo 'progress 1 6'; echo 'kestrel-tool diff: b.ply: bad "
                                   "header' >&2; exit 1")));
    QVERIFY2(w.run(&error), qPrintable(error));
    QVERIFY(w.running());
    QVERIFY(!w.runButton()->isEnabled() && w.cancelButton()->isEnabled());
    QVERIFY(ended.wait(5000));
    QCOMPARE(ended.last().at(0).toBool(), false);
    const QString message = ended.last().at(1).toString();
    QVERIFY2(message.contains(QLatin1String("b.ply: bad header")), qPrintable(message));
    QCOMPARE(w.statusLabel()->text(), message);
    QVERIFY(!w.result());
    QFile args(dir.filePath(QStringLiteral("args.txt")));
    QVERIFY(args.open(QIODevice::ReadOnly));
    const QStringList passed = QString::fromUtf8(args.readAll()).trimmed().split('\n');
    QCOMPARE(passed, w.lastArguments());
    QCOMPARE(passed.at(passed.indexOf("--init") + 1), QStringLiteral("0.5,-1.25,0.1,12.5"));
    QCOMPARE(passed.at(passed.indexOf("--threshold") + 1), QStringLiteral("0.2"));
    QVERIFY(w.runButton()->isEnabled());

    // Exit 0 but no usable result (not JSON; then JSON whose files are missing).
    w.setToolPath(writeDouble(dir.path(), QStringLiteral("echo 'compared, trust me'")));
    QVERIFY(w.run(&error));
    QVERIFY(ended.wait(5000));
    QCOMPARE(ended.last().at(0).toBool(), false);
    QVERIFY2(ended.last().at(1).toString().contains(QLatin1String("cannot be read")),
             qPrintable(ended.last().at(1).toString()));
    QFile json(dir.filePath(QStringLiteral("r.json")));
    QVERIFY(json.open(QIODevice::WriteOnly));
    json.write(kJson);
    json.close();
    w.setToolPath(writeDouble(dir.path(), QStringLiteral("cat '%1'").arg(json.fileName())));
    QVERIFY(w.run(&error));
    QVERIFY(ended.wait(5000));
    QCOMPARE(ended.last().at(0).toBool(), false);
    QVERIFY2(ended.last().at(1).toString().contains(QLatin1String("appeared.pcd")),
             qPrintable(ended.last().at(1).toString()));
    QVERIFY(!w.result());
    QCOMPARE(w.clusterTable()->rowCount(), 0);

    // Cancelled: ends promptly, says so, keeps the state.
    w.setToolPath(writeDouble(dir.path(), QStringLiteral("echo 'stage load'; exec sleep 30")));
    QVERIFY(w.run(&error));
    QVERIFY(!w.run(&error));  // one at a time
    QVERIFY2(error.contains(QLatin1String("already running")), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(dir.filePath(QStringLiteral("args.txt"))), 5000);
    w.cancel();
    QVERIFY(ended.wait(5000));
    QCOMPARE(ended.last().at(0).toBool(), false);
    QVERIFY2(ended.last().at(1).toString().contains(QLatin1String("cancelled")),
             qPrintable(ended.last().at(1).toString()));
    QVERIFY(!w.running());
    QVERIFY(!w.result());
    QCOMPARE(w.view()->pointCount(), kSmall.size());
}

// Two flight logs: the tool is asked for what each flight saw (--not-observed), the points only
// one flight saw are shown, listed and marked as "not observed", apart from the changes; a log
// and a cloud are not compared.
void TestCompare::flightLogsAreComparedWithWhatEachFlightSaw() {
    QTemporaryDir dir;
    const QString a = writeShortFlightLog(dir.filePath(QStringLiteral("a.kbb")), false);
    const QString b = writeShortFlightLog(dir.filePath(QStringLiteral("b.kbb")), false);
    // The arguments: --not-observed for logs only.
    CompareRequest req;
    req.a = a;
    req.b = b;
    QVERIFY(req.logs());
    QStringList args = diffArguments(req, dir.path());
    QVERIFY(args.contains(QLatin1String("--not-observed")));
    QCOMPARE(args.at(args.indexOf(QLatin1String("--not-observed")) + 1),
             dir.filePath(QLatin1String(kNotObservedPcd)));
    req.b = dir.filePath(QStringLiteral("b.ply"));
    QVERIFY(!req.logs());
    QVERIFY(!diffArguments(req, dir.path()).contains(QLatin1String("--not-observed")));

    // The JSON: the third kind, its count; a log result without the count is refused.
    QString error;
    const auto r = parseDiffJson(kLogsJson, &error);
    QVERIFY2(r, qPrintable(error));
    QVERIFY(r->visibility_checked);
    QCOMPARE(r->not_observed_points, 4);
    QCOMPARE(r->clusters[0].kind, CompareCluster::Kind::NotObserved);
    QVERIFY(clustersCsv(*r).split('\n')[1].startsWith("1,not_observed,4,"));
    QByteArray no_count = kLogsJson;
    no_count.replace("\"not_observed_points\": 4", "\"not_observed_points\": null");
    QVERIFY(!parseDiffJson(no_count, &error));
    QVERIFY2(error.contains(QLatin1String("not_observed_points")), qPrintable(error));
    const auto clouds = parseDiffJson(kJson, &error);  // the tool's output for clouds
    QVERIFY(clouds && !clouds->visibility_checked && clouds->not_observed_points == 0);

    CompareWindow w;
    QVERIFY2(w.loadReference(a, &error), qPrintable(error));
    QCOMPARE(w.view()->pointCount(), std::size_t(11));  // the log's scans, re-projected
    // A log against a cloud: refused, with the reason.
    const QString cloud = dir.filePath(QStringLiteral("b.xyz"));
    QVERIFY(writeXyz(cloud, kSmall));
    QVERIFY(w.loadNew(cloud, &error));
    QVERIFY(!w.run(&error));
    QVERIFY2(error.contains(QLatin1String("two flight logs or two clouds")), qPrintable(error));

    // Two logs, against a stand-in that writes the tool's point files and prints its JSON.
    QVERIFY2(w.loadNew(b, &error), qPrintable(error));
    const std::vector<ComparePoint> appeared = {{2, -1, 0.5}, {2.05, -1, 0.5}, {2, -0.95, 0.5}};
    const std::vector<ComparePoint> gone = {{-1, 2, 1}, {-1.05, 2, 1}};
    const std::vector<ComparePoint> unseen = {{5, 3, 1}, {5, 3.2, 1}, {5, 2.8, 1}, {5, 3, 1.3}};
    std::string why;
    for (const auto& [name, pts] :
         {std::pair{"ap.pcd", &appeared}, std::pair{"di.pcd", &gone}, std::pair{"no.pcd", &unseen}})
        QVERIFY(widgets::writeCloud(dir.filePath(QLatin1String(name)).toStdString(),
                                    widgets::CloudFormat::Pcd, *pts, &why));
    QFile json(dir.filePath(QStringLiteral("logs.json")));
    QVERIFY(json.open(QIODevice::WriteOnly));
    json.write(kLogsJson);
    json.close();
    w.setToolPath(
        writeDouble(dir.path(), QStringLiteral("while [ $# -gt 0 ]; do case \"$1\" in\n"
                                               "  --appeared) cp '%1/ap.pcd' \"$2\"; shift ;;\n"
                                               "  --disappeared) cp '%1/di.pcd' \"$2\"; shift ;;\n"
                                               "  --not-observed) cp '%1/no.pcd' \"$2\"; shift ;;\n"
                                               "esac; shift; done\ncat '%1/logs.json'")
                                    .arg(dir.path())));
    QSignalSpy ended(&w, &CompareWindow::runEnded);
    QVERIFY2(w.run(&error), qPrintable(error));
    QVERIFY(ended.wait(10000));
    QVERIFY2(ended.last().at(0).toBool(), qPrintable(ended.last().at(1).toString()));
    QVERIFY2(ended.last().at(1).toString().contains(QLatin1String("2 change clusters")) &&
                 ended.last().at(1).toString().contains(QLatin1String("not observed")),
             qPrintable(ended.last().at(1).toString()));
    QCOMPARE(w.notObserved().size(), unseen.size());

    // The table names the three kinds.
    QTableWidget* t = w.clusterTable();
    QCOMPARE(t->rowCount(), 3);
    QCOMPARE(t->item(0, 1)->text(), QStringLiteral("not observed"));
    QCOMPARE(t->item(1, 1)->text(), QStringLiteral("appeared"));
    QCOMPARE(t->item(2, 1)->text(), QStringLiteral("disappeared"));
    // The view: both previews unchanged, the tool's points over them with their kinds.
    QCOMPARE(w.view()->colourMode(), widgets::CloudView::ColourMode::Label);
    QCOMPARE(w.view()->pointCount(), std::size_t(11 + 11 + 3 + 2 + 4));
    std::size_t count[CompareWindow::kChangeLabels] = {};
    for (std::size_t i = 0; i < w.view()->pointCount(); ++i)
        ++count[w.view()->pointLabel(i)];
    QCOMPARE(count[CompareWindow::kUnchanged], std::size_t(22));
    QCOMPARE(count[CompareWindow::kAppeared], appeared.size());
    QCOMPARE(count[CompareWindow::kDisappeared], gone.size());
    QCOMPARE(count[CompareWindow::kNotObserved], unseen.size());
    QCOMPARE(count[CompareWindow::kMoved], std::size_t(0));
    // Each kind its own colour, named in the legend; the markers say which is which.
    std::set<QRgb> colours;
    for (int k = 0; k < CompareWindow::kChangeLabels; ++k)
        colours.insert(CompareWindow::labelColour(k).rgb());
    QCOMPARE(colours.size(), std::size_t(CompareWindow::kChangeLabels));
    QCOMPARE(w.view()->labelPalette()[CompareWindow::kNotObserved].colour,
             CompareWindow::labelColour(CompareWindow::kNotObserved));
    QStringList names;
    for (const auto& e : w.legend()->entries())
        names << e.text;
    QVERIFY2(names.filter(QLatin1String("not observed")).size() == 1, qPrintable(names.join(", ")));
    const auto markers = w.view()->markers(QLatin1String(CompareWindow::kClusterMarkers));
    QCOMPARE(markers.size(), 3u);
    QCOMPARE(markers[0].text, QStringLiteral("#1 not observed"));
    QCOMPARE(markers[0].colour, CompareWindow::labelColour(CompareWindow::kNotObserved));
    QCOMPARE(markers[1].text, QStringLiteral("#2 appeared"));
    // A cluster of them is framed and its points drawn like the changes'.
    t->selectRow(0);
    QCOMPARE(w.shownCluster(), 0);
    QVERIFY((w.view()->cameraPose().focal - Eigen::Vector3d(5, 3, 1)).norm() < 1e-6);
}

#ifdef KESTREL_TOOL_PATH
namespace {

std::vector<ComparePoint> sample(const char* name, unsigned seed) {
    std::string error;
    const auto s = sim::loadScenario(std::string(KESTREL_CLOUD_TEST_DATA) + "/" + name, &error);
    if (!s) qFatal("%s", error.c_str());
    return test::sampleBoxes(*s, 0.06, seed);
}

// Runs the window's comparison with the real tool and checks the scenario pair's three changes:
// crate A gone from (2, 2) and there at (2, -0.5) (1 × 1 m), crate B gone from (-2, -2)
// (0.8 × 1.2 m); nothing else.
void compareScenarioPair(CompareWindow& w, const QTemporaryDir& dir, double b_yaw_rad,
                         const Eigen::Vector3d& b_shift) {
    const auto a_pts = sample("storeroom_before.scn", 11);
    const auto b_pts = test::moved(sample("storeroom_after.scn", 12), b_yaw_rad, b_shift);
    const QString a = dir.filePath(QStringLiteral("a.ply")),
                  b = dir.filePath(QStringLiteral("b.pcd"));
    std::string why;
    QVERIFY(widgets::writeCloud(a.toStdString(), widgets::CloudFormat::Ply, a_pts, &why));
    QVERIFY(widgets::writeCloud(b.toStdString(), widgets::CloudFormat::Pcd, b_pts, &why));
    QString error;
    QVERIFY2(w.loadReference(a, &error), qPrintable(error));
    QVERIFY2(w.loadNew(b, &error), qPrintable(error));
    w.setToolPath(QStringLiteral(KESTREL_TOOL_PATH));
    QSignalSpy ended(&w, &CompareWindow::runEnded);
    QVERIFY2(w.run(&error), qPrintable(error));
    QVERIFY(ended.wait(60000));
    QVERIFY2(ended.last().at(0).toBool(), qPrintable(ended.last().at(1).toString()));

    const CompareResult& r = *w.result();
    QVERIFY(r.converged);
    // B was turned by b_yaw and shifted: the alignment undoes it.
    const Eigen::Matrix4d expected = Eigen::Matrix4d(
        (Eigen::Translation3d(b_shift) * Eigen::AngleAxisd(b_yaw_rad, Eigen::Vector3d::UnitZ()))
            .inverse()
            .matrix());
    QVERIFY2((r.b_to_a.topRightCorner<3, 1>() - expected.topRightCorner<3, 1>()).norm() < 0.02,
             qPrintable(w.alignmentLabel()->text()));
    const double yaw_err = std::remainder(r.yawDeg() + b_yaw_rad * 180 / std::numbers::pi, 360.0);
    QVERIFY2(std::abs(yaw_err) < 0.2, qPrintable(w.alignmentLabel()->text()));
    QVERIFY(w.alignmentLabel()->text().contains(QLatin1String("RMS")));

    // Exactly the three changes, in the table as in the result.
    QTableWidget* t = w.clusterTable();
    QCOMPARE(t->rowCount(), 3);
    struct Expect {
        const char* kind;
        double x, y, sx, sy;
    };
    const Expect expect[] = {{"disappeared", 2, 2, 1, 1},
                             {"appeared", 2, -0.5, 1, 1},
                             {"disappeared", -2, -2, 0.8, 1.2}};
    for (const Expect& e : expect) {
        int found = 0;
        for (int row = 0; row < t->rowCount(); ++row) {
            const auto num = [&](int col) { return t->item(row, col)->text().toDouble(); };
            if (t->item(row, 1)->text() == QLatin1String(e.kind) && std::abs(num(3) - e.x) < 0.15 &&
                std::abs(num(4) - e.y) < 0.15 && std::abs(num(6) - e.sx) < 0.1 &&
                std::abs(num(7) - e.sy) < 0.1) {
                ++found;
                QCOMPARE(t->item(row, 2)->text().toLongLong(),
                         r.clusters[static_cast<std::size_t>(row)].points);
            }
        }
        QVERIFY2(found == 1, e.kind);
    }
    // Crate A moved: its two rows name each other; crate B's row names none.
    QCOMPARE(r.moves.size(), 1u);
    const int from = r.moves[0].from, to = r.moves[0].to;
    QVERIFY(std::abs(r.moves[0].shift.y() + 2.5) < 0.05 && std::abs(r.moves[0].shift.x()) < 0.05);
    const double moved_m = r.moves[0].shift.norm();
    QCOMPARE(t->item(from, 9)->text(),
             QStringLiteral("to #%1, %2 m").arg(to + 1).arg(moved_m, 0, 'f', 2));
    QCOMPARE(t->item(to, 9)->text(), QStringLiteral("from #%1").arg(from + 1));
    QCOMPARE(t->item(3 - from - to, 9)->text(), QString());

    // The view: A and aligned B in label mode; the changed points, and only they (bar a few
    // within the colouring's 5 mm of one), take their kind — crate A's two places "moved".
    QCOMPARE(w.view()->colourMode(), widgets::CloudView::ColourMode::Label);
    QCOMPARE(w.view()->pointCount(), a_pts.size() + b_pts.size());
    std::size_t count[CompareWindow::kChangeLabels] = {};
    for (std::size_t i = 0; i < w.view()->pointCount(); ++i) {
        const int label = w.view()->pointLabel(i);
        QVERIFY(label < CompareWindow::kChangeLabels);
        ++count[label];
    }
    const auto cluster_points = [&](int i) {
        return std::size_t(r.clusters[static_cast<std::size_t>(i)].points);
    };
    const std::size_t moved = cluster_points(from) + cluster_points(to);
    const std::size_t changed = std::size_t(r.appeared_points + r.disappeared_points);
    const std::size_t labelled = count[CompareWindow::kAppeared] +
                                 count[CompareWindow::kDisappeared] + count[CompareWindow::kMoved];
    QVERIFY2(labelled >= changed && labelled <= changed * 1.01,
             qPrintable(QString::number(labelled)));
    QVERIFY2(count[CompareWindow::kMoved] >= moved && count[CompareWindow::kMoved] <= moved * 1.02,
             qPrintable(QString::number(count[CompareWindow::kMoved])));
    // Crate B's removal is the only plain disappearance; every appeared point is crate A's.
    const std::size_t removed = cluster_points(3 - from - to);
    QVERIFY2(count[CompareWindow::kDisappeared] >= removed &&
                 count[CompareWindow::kDisappeared] <= removed * 1.02,
             qPrintable(QString::number(count[CompareWindow::kDisappeared])));
    QVERIFY2(count[CompareWindow::kAppeared] <= changed / 100,
             qPrintable(QString::number(count[CompareWindow::kAppeared])));
    QCOMPARE(w.appeared().size(), std::size_t(r.appeared_points));
    // The legend names the kinds in the view's colours.
    QVERIFY(w.legend()->categorical());
    QStringList names;
    for (const auto& e : w.legend()->entries())
        names << e.text;
    for (const char* kind : {"unchanged", "appeared", "disappeared", "moved"})
        QVERIFY2(names.filter(QLatin1String(kind)).size() >= 1, qPrintable(names.join(", ")));
    QCOMPARE(w.legend()->entries()[CompareWindow::kMoved].colour,
             w.view()->labelPalette()[CompareWindow::kMoved].colour);
    // A marker on each cluster's centre, named by its number and kind; none highlighted yet.
    auto markers = w.view()->markers(QLatin1String(CompareWindow::kClusterMarkers));
    QCOMPARE(markers.size(), r.clusters.size());
    for (std::size_t i = 0; i < markers.size(); ++i) {
        QCOMPARE(markers[i].position, r.clusters[i].centroid);
        QVERIFY2(markers[i].text.startsWith(QStringLiteral("#%1 ").arg(i + 1)),
                 qPrintable(markers[i].text));
        QVERIFY(!markers[i].highlighted);
    }
    QCOMPARE(markers[std::size_t(from)].text,
             QStringLiteral("#%1 moved to #%2").arg(from + 1).arg(to + 1));
    QCOMPARE(markers[std::size_t(3 - from - to)].text,
             QStringLiteral("#%1 disappeared").arg(4 - from - to));
    QCOMPARE(markers[std::size_t(3 - from - to)].colour,
             CompareWindow::labelColour(CompareWindow::kDisappeared));

    // Selecting a cluster frames it.
    t->selectRow(2);
    const CompareCluster& c = r.clusters[2];
    QVERIFY((w.view()->cameraPose().focal - (c.min + c.max) / 2).norm() < 1e-6);
    // ... and highlights its marker alone.
    QCOMPARE(w.shownCluster(), 2);
    markers = w.view()->markers(QLatin1String(CompareWindow::kClusterMarkers));
    for (std::size_t i = 0; i < markers.size(); ++i)
        QCOMPARE(markers[i].highlighted, i == 2);
    t->selectRow(0);
    QVERIFY(w.view()->markers(QLatin1String(CompareWindow::kClusterMarkers))[0].highlighted);
    QVERIFY(!w.view()->markers(QLatin1String(CompareWindow::kClusterMarkers))[2].highlighted);

    // Export: the labelled differences and the cluster list, read back.
    QStringList written;
    QVERIFY(!w.exportDifferences(dir.filePath(QStringLiteral("d.txt")), &written, &error));
    QVERIFY2(error.contains(QLatin1String(".ply or .pcd")), qPrintable(error));
    for (const char* name : {"out/d.ply", "out/d.pcd"}) {
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("out")));
        const QString path = dir.filePath(QLatin1String(name));
        QVERIFY2(w.exportDifferences(path, &written, &error), qPrintable(error));
        QCOMPARE(written.size(), 2);
        QCOMPARE(written[0], path);
        QVERIFY(written[1].endsWith(QLatin1String("/out/d_clusters.csv")));
        const auto back = widgets::readCloud(path.toStdString(), &why);
        QVERIFY2(back, why.c_str());
        QCOMPARE(back->size(), std::size_t(r.appeared_points + r.disappeared_points));
        QFile csv(written[1]);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = csv.readAll().trimmed().split('\n');
        QCOMPARE(rows.size(), 4);
        QVERIFY(rows[0].startsWith("number,kind,points,centre_x"));
        QVERIFY(rows[1 + from].endsWith(QByteArray::number(to + 1) + "," +
                                        QByteArray::number(moved_m, 'f', 3)));
        QCOMPARE(rows.count(QByteArray()), 0);
    }
}

}  // namespace

void TestCompare::scenarioPairAutomatic() {
    QTemporaryDir dir;
    CompareWindow w;
    w.setThreshold(0.1);
    compareScenarioPair(w, dir, 0.05, {0.3, 0.2, 0});
    QVERIFY(!w.lastArguments().contains("--init"));
    // Changing the alignment afterwards brings the preview back (A alone in the cloud layer,
    // flat); the result's table and export stay.
    const std::size_t shown = w.view()->pointCount();
    w.setManualAlignment(true);
    QTRY_COMPARE_WITH_TIMEOUT(w.view()->colourMode(), widgets::CloudView::ColourMode::Flat, 5000);
    QVERIFY(w.view()->pointCount() < shown);
    QCOMPARE(w.clusterTable()->rowCount(), 3);
    QStringList written;
    QString error;
    QVERIFY2(w.exportDifferences(dir.filePath(QStringLiteral("again.ply")), &written, &error),
             qPrintable(error));
}

// 45° and (3, −2) m apart, beyond the automatic starts; the operator's guess is 4° and 0.2 m off.
void TestCompare::scenarioPairFromAManualGuess() {
    QTemporaryDir dir;
    CompareWindow w;
    const double yaw = std::numbers::pi / 4;
    const Eigen::Vector3d shift(3, -2, 0);
    // B→A exactly: turn by −45°, then shift by −R(−45°)·shift.
    const Eigen::Vector3d t = -(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * shift);
    w.setManualAlignment(true);
    w.setManualInit({t.x() + 0.2, t.y(), 0, -45 + 4});
    compareScenarioPair(w, dir, yaw, shift);
    const QStringList args = w.lastArguments();
    QVERIFY(args.contains("--init"));
    QCOMPARE(args.at(args.indexOf("--init") + 1).split(',').size(), 4);
    QCOMPARE(args.at(args.indexOf("--init") + 1).split(',').at(3), QStringLiteral("-41"));
}
#endif

QTEST_MAIN(TestCompare)
#include "tst_compare.moc"
