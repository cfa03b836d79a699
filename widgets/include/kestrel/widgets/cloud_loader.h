// CloudLoader: reads a cloud file (cloud_file.h: PLY, PCD, XYZ CSV, XYZ) on a worker thread so the
// GUI stays responsive while a large file is parsed (5·10⁶ points take seconds). A dumb helper:
// start() hands the path to a new thread running readCloud(); the result comes back on the
// loader's (GUI) thread as loaded() or failed(). Only the latest start() counts: starting again
// or cancel() makes the earlier read's result be dropped (the read itself runs to its end — the
// reader cannot be interrupted — then its thread ends and frees the points). A loader destroyed
// while a read runs drops its result the same way; the thread ends on its own.
// The caller still appends the points to its CloudView on the GUI thread.
// The result is posted through the QCoreApplication object: it must outlive a running read.
// Threads: construct and call on the GUI thread; signals are emitted there.
#pragma once

#include <QObject>
#include <QString>
#include <vector>

#include "kestrel/widgets/cloud_view.h"

namespace kestrel::widgets {

class CloudLoader : public QObject {
    Q_OBJECT
  public:
    explicit CloudLoader(QObject* parent = nullptr);
    ~CloudLoader() override;

    // Starts reading `path` (dropping the result of a read still running).
    void start(const QString& path);
    // Drops the result of the read running, if any; no signal follows for it.
    void cancel();
    bool running() const { return running_; }
    QString path() const { return path_; }

  signals:
    // The points of `path`, in file order (emitted on the loader's thread).
    void loaded(const QString& path, const std::vector<kestrel::widgets::CloudPoint>& points);
    // The reader's reason ("FILE: reason").
    void failed(const QString& path, const QString& error);

  private:
    void finish(quint64 generation, const QString& path, bool ok,
                const std::vector<CloudPoint>& points, const QString& error);

    quint64 generation_ = 0;  // the latest start(); results of earlier ones are dropped
    bool running_ = false;
    QString path_;
};

}  // namespace kestrel::widgets
