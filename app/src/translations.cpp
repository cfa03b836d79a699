#include "kestrel/station/translations.h"

#include <QCoreApplication>
#include <QFile>
#include <QLibraryInfo>

namespace kestrel::station {

Translations::Translations(QObject* parent) : QObject(parent) {}

Translations::~Translations() {
    removeTranslators();
}

QStringList Translations::available() {
    return {QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("fr")};
}

QString Translations::nativeName(const QString& code) {
    // Each language under its own name, so anyone can find theirs whatever is shown now.
    if (code == QLatin1String("de")) return QStringLiteral("Deutsch");
    if (code == QLatin1String("fr")) return QStringLiteral("Français");
    if (code == QLatin1String("en")) return QStringLiteral("English");
    return code;
}

QString Translations::resourcePath(const QString& code) {
    if (code == QLatin1String("en")) return {};
    return QStringLiteral(":/i18n/kestrel_%1.qm").arg(code);
}

void Translations::removeTranslators() {
    if (ours_) QCoreApplication::removeTranslator(ours_.get());
    if (qt_) QCoreApplication::removeTranslator(qt_.get());
    ours_.reset();
    qt_.reset();
}

bool Translations::setLanguage(const QString& code, QString* error) {
    if (!available().contains(code)) {
        if (error) {
            *error = tr("unknown language '%1' (available: %2)")
                         .arg(code, available().join(QStringLiteral(", ")));
        }
        return false;
    }
    std::unique_ptr<QTranslator> ours;
    std::unique_ptr<QTranslator> qt;
    if (code != QLatin1String("en")) {
        ours = std::make_unique<QTranslator>();
        if (!ours->load(resourcePath(code))) {
            if (error) *error = tr("the translation %1 is missing").arg(resourcePath(code));
            return false;
        }
        // Qt's own strings (dialog buttons, context menus), when the system ships them.
        qt = std::make_unique<QTranslator>();
        if (!qt->load(QStringLiteral("qtbase_") + code,
                      QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            qt.reset();
        }
    }
    removeTranslators();
    ours_ = std::move(ours);
    qt_ = std::move(qt);
    if (qt_) QCoreApplication::installTranslator(qt_.get());
    if (ours_) QCoreApplication::installTranslator(ours_.get());
    const bool changed = code != language_;
    language_ = code;
    if (changed) emit languageChanged(code);
    return true;
}

}  // namespace kestrel::station
