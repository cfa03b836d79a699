#include "kestrel/widgets/cloud_loader.h"

#include <QCoreApplication>
#include <QPointer>
#include <QThread>
#include <memory>
#include <string>

#include "kestrel/widgets/cloud_file.h"

namespace kestrel::widgets {

CloudLoader::CloudLoader(QObject* parent) : QObject(parent) {}

CloudLoader::~CloudLoader() = default;

void CloudLoader::start(const QString& path) {
    const quint64 generation = ++generation_;
    running_ = true;
    path_ = path;
    // The result goes back through the application object's event queue (which outlives this
    // loader) to a guarded pointer checked on the GUI thread: a loader destroyed meanwhile
    // receives nothing, and the worker never touches it.
    const QPointer<CloudLoader> self(this);
    QObject* const home = QCoreApplication::instance();
    QThread* worker = QThread::create([self, home, generation, path] {
        std::string why;
        auto points = readCloud(path.toStdString(), &why);
        auto result = std::make_shared<std::vector<CloudPoint>>(points ? std::move(*points)
                                                                       : std::vector<CloudPoint>{});
        const bool ok = points.has_value();
        const QString error = QString::fromStdString(why);
        QMetaObject::invokeMethod(
            home,
            [self, generation, path, ok, result, error] {
                if (self) self->finish(generation, path, ok, *result, error);
            },
            Qt::QueuedConnection);
    });
    worker->setObjectName(QStringLiteral("cloud-loader"));
    connect(worker, &QThread::finished, worker, &QObject::deleteLater);
    worker->start(QThread::LowPriority);
}

void CloudLoader::cancel() {
    ++generation_;
    running_ = false;
}

void CloudLoader::finish(quint64 generation, const QString& path, bool ok,
                         const std::vector<CloudPoint>& points, const QString& error) {
    if (generation != generation_) return;  // superseded or cancelled
    running_ = false;
    if (ok)
        emit loaded(path, points);
    else
        emit failed(path, error);
}

}  // namespace kestrel::widgets
