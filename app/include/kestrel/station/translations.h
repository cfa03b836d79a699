// Translations: the station's languages at run time. English is the source language (no
// translator); German and French come from the .qm files compiled from translations/*.ts and
// embedded under :/i18n/ (kestrel_de.qm, kestrel_fr.qm). setLanguage() removes the previous
// translators and installs the new ones (ours, plus Qt's own qtbase_<code>.qm when the system has
// it); QCoreApplication then sends QEvent::LanguageChange to every widget, and each retranslates
// itself in changeEvent(). GUI thread only; needs a QCoreApplication.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTranslator>

#include <memory>

namespace kestrel::station {

class Translations : public QObject {
    Q_OBJECT
  public:
    explicit Translations(QObject* parent = nullptr);
    ~Translations() override;

    static QStringList available();                    // "en", "de", "fr"
    static QString nativeName(const QString& code);    // "English", "Deutsch", "Français"
    static QString resourcePath(const QString& code);  // ":/i18n/kestrel_de.qm" ("" for en)

    // False with `error` set (and the current language kept) for an unknown code or a missing
    // resource.
    bool setLanguage(const QString& code, QString* error = nullptr);
    QString language() const { return language_; }

  signals:
    void languageChanged(const QString& code);

  private:
    void removeTranslators();

    QString language_ = QStringLiteral("en");
    std::unique_ptr<QTranslator> ours_;
    std::unique_ptr<QTranslator> qt_;
};

}  // namespace kestrel::station
