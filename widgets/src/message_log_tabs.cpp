#include "kestrel/widgets/message_log_tabs.h"

#include <QCoreApplication>

namespace kestrel::widgets {

namespace {
constexpr unsigned bit(MessageLevel level) {
    return 1u << static_cast<unsigned>(level);
}
}  // namespace

const std::vector<MessageTab>& messageTabs() {
    // QT_TRANSLATE_NOOP: lupdate finds the titles; MessageLogView translates them at display time.
    static const std::vector<MessageTab> tabs{
        {QStringLiteral("general"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "General"),
         kAllLevels,
         {}},
        {QStringLiteral("warnings"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Warnings"),
         bit(MessageLevel::Warning),
         {}},
        {QStringLiteral("errors"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Errors"),
         bit(MessageLevel::Error),
         {}},
        {QStringLiteral("fatals"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Fatals"),
         bit(MessageLevel::Fatal),
         {}},
        {QStringLiteral("safety"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Safety"),
         kAllLevels,
         {"Safety", "Checklist", "Watchdog", "Failsafe", "Geofence", "Battery"}},
        {QStringLiteral("server"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Server"),
         kAllLevels,
         {"Server", "Daemon", "Session", "Messenger"}},
        {QStringLiteral("broadcaster"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Broadcaster"),
         kAllLevels,
         {"Broadcaster", "Telemetry", "Stream"}},
        {QStringLiteral("devices"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Devices"),
         kAllLevels,
         {"Devices", "Lidar", "Imu", "Sonar", "Baro", "Dosimeter", "Sensors", "Motors", "Sim",
          "Gamepad"}},
        {QStringLiteral("target"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "Target"),
         kAllLevels,
         {"Target", "Control", "Planner", "Mission", "Navigation", "Estimator", "Slam", "PieEye"}},
        {QStringLiteral("rllc"),
         QT_TRANSLATE_NOOP("kestrel::widgets::MessageLogView", "RLLC"),
         kAllLevels,
         {"RLLC", "Link", "Station"}},
    };
    return tabs;
}

int messageTabIndex(const QString& id) {
    const auto& tabs = messageTabs();
    for (std::size_t i = 0; i < tabs.size(); ++i) {
        if (tabs[i].id == id) return static_cast<int>(i);
    }
    return -1;
}

bool tabAccepts(const MessageTab& tab, MessageLevel level, const QString& source) {
    if (!(tab.levels & bit(level))) return false;
    if (tab.sources.isEmpty()) return true;
    return tab.sources.contains(source, Qt::CaseInsensitive);
}

int messageTabForLevel(MessageLevel level) {
    switch (level) {
        case MessageLevel::Info:
            return messageTabIndex(QStringLiteral("general"));
        case MessageLevel::Warning:
            return messageTabIndex(QStringLiteral("warnings"));
        case MessageLevel::Error:
            return messageTabIndex(QStringLiteral("errors"));
        case MessageLevel::Fatal:
            return messageTabIndex(QStringLiteral("fatals"));
    }
    return 0;
}

}  // namespace kestrel::widgets
