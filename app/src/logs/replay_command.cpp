#include "kestrel/station/logs/replay_command.h"

#include <QApplication>

#include <cstdio>

#include "kestrel/station/link/replay_link.h"
#include "kestrel/station/logs/replay_bar.h"
#include "kestrel/station/main_window.h"

namespace kestrel::station {

int runReplay(const QString& log, std::optional<qint64> session, const QString& language) {
    ReplayLink link;
    QString error;
    if (!link.load(log, session, &error)) {
        std::fprintf(stderr, "kestrel-station: --replay: %s\n", qPrintable(error));
        return 2;
    }
    MainWindowOptions options;
    options.gamepad = false;  // a replay flies nothing
    MainWindow window(link, nullptr, options);
    if (!language.isEmpty()) window.setLanguage(language);
    auto* bar = new ReplayBar(link, &window);
    window.addToolBar(Qt::BottomToolBarArea, bar);
    window.show();
    link.open();
    link.play();
    return QApplication::exec();
}

}  // namespace kestrel::station
