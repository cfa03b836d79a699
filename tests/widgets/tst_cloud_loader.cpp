// CloudLoader reads cloud files on a worker thread: the points (or the reader's reason) come back
// on the GUI thread, only the latest start() is answered, cancel() drops a read, and a loader
// destroyed while its read runs neither crashes nor is called. Offscreen, no GL.
#include <QCoreApplication>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_loader.h"

using kestrel::widgets::CloudLoader;
using kestrel::widgets::CloudPoint;

class TestCloudLoader : public QObject {
    Q_OBJECT
  private slots:
    void loadsOnAWorkerAndAnswersOnTheGuiThread() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("c.pcd"));
        const std::vector<CloudPoint> pts = {{1, 2, 3}, {-4.5f, 0.25f, 7}};
        std::string why;
        QVERIFY(kestrel::widgets::writeCloud(path.toStdString(), kestrel::widgets::CloudFormat::Pcd,
                                             pts, &why));
        CloudLoader loader;
        std::vector<CloudPoint> got;
        QThread* answered_on = nullptr;
        connect(&loader, &CloudLoader::loaded, this,
                [&](const QString& p, const std::vector<CloudPoint>& points) {
                    QCOMPARE(p, path);
                    got = points;
                    answered_on = QThread::currentThread();
                });
        QSignalSpy loaded(&loader, &CloudLoader::loaded);
        QSignalSpy failed(&loader, &CloudLoader::failed);
        loader.start(path);
        QVERIFY(loader.running());
        QCOMPARE(loader.path(), path);
        QCOMPARE(loaded.count(), 0);  // never synchronously
        QVERIFY(loaded.wait(10000));
        QVERIFY(!loader.running());
        QCOMPARE(got, pts);
        QCOMPARE(answered_on, QCoreApplication::instance()->thread());
        QCOMPARE(failed.count(), 0);

        loader.start(dir.filePath(QStringLiteral("none.ply")));
        QVERIFY(failed.wait(10000));
        QVERIFY2(
            failed.last().at(1).toString().startsWith(dir.filePath(QStringLiteral("none.ply"))),
            qPrintable(failed.last().at(1).toString()));
        QCOMPARE(loaded.count(), 1);
    }

    void onlyTheLatestStartIsAnsweredAndCancelDrops() {
        QTemporaryDir dir;
        const QString a = dir.filePath(QStringLiteral("a.xyz")),
                      b = dir.filePath(QStringLiteral("b.xyz"));
        std::string why;
        QVERIFY(kestrel::widgets::writeCloud(a.toStdString(), kestrel::widgets::CloudFormat::Xyz,
                                             {{1, 1, 1}}, &why));
        QVERIFY(kestrel::widgets::writeCloud(b.toStdString(), kestrel::widgets::CloudFormat::Xyz,
                                             {{2, 2, 2}, {3, 3, 3}}, &why));
        CloudLoader loader;
        QSignalSpy loaded(&loader, &CloudLoader::loaded);
        QSignalSpy failed(&loader, &CloudLoader::failed);
        loader.start(a);
        loader.start(b);
        QVERIFY(loaded.wait(10000));
        QTest::qWait(200);  // a's result, had it not been dropped
        QCOMPARE(loaded.count(), 1);
        QCOMPARE(loaded.last().at(0).toString(), b);
        loader.start(a);
        loader.cancel();
        QVERIFY(!loader.running());
        QTest::qWait(500);
        QCOMPARE(loaded.count(), 1);
        QCOMPARE(failed.count(), 0);
    }

    void destroyedWhileReadingIsNeverCalled() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("big.ply"));
        std::vector<CloudPoint> big(500'000, CloudPoint{1, 2, 3});
        std::string why;
        QVERIFY(kestrel::widgets::writeCloud(path.toStdString(), kestrel::widgets::CloudFormat::Ply,
                                             big, &why));
        {
            auto* loader = new CloudLoader;
            loader->start(path);
            delete loader;  // the read still runs; its result must find nobody
        }
        QTest::qWait(1500);  // the worker ends and its answer is dropped
        CloudLoader again;
        QSignalSpy loaded(&again, &CloudLoader::loaded);
        again.start(path);
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.last().at(1).value<std::vector<CloudPoint>>().size(), big.size());
    }
};

QTEST_MAIN(TestCloudLoader)
#include "tst_cloud_loader.moc"
