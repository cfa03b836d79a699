#include "kestrel/station/main_window.h"

#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include "kestrel/protocol/key_file.h"
#include "kestrel/protocol/verbs.h"
#include "kestrel/station/options.h"
#include "kestrel/station/telemetry_panel.h"
#include "kestrel/widgets/connection_indicator.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"

namespace kestrel::station {

namespace {

widgets::MessageLevel toWidget(rllc::Level level) {
    switch (level) {
        case rllc::Level::Info:
            return widgets::MessageLevel::Info;
        case rllc::Level::Warning:
            return widgets::MessageLevel::Warning;
        case rllc::Level::Error:
            return widgets::MessageLevel::Error;
        case rllc::Level::Fatal:
            return widgets::MessageLevel::Fatal;
    }
    return widgets::MessageLevel::Info;
}

widgets::ConnectionIndicator::State toWidget(LinkStatus::State state) {
    using W = widgets::ConnectionIndicator::State;
    switch (state) {
        case LinkStatus::State::Disconnected:
            return W::Disconnected;
        case LinkStatus::State::Connecting:
            return W::Connecting;
        case LinkStatus::State::Authenticating:
            return W::Authenticating;
        case LinkStatus::State::Connected:
            return W::Connected;
        case LinkStatus::State::Reconnecting:
            return W::Reconnecting;
        case LinkStatus::State::Failed:
            return W::Failed;
    }
    return W::Disconnected;
}

QString roleName(rllc::Role role) {
    return QString::fromLatin1(rllc::toString(role));
}

}  // namespace

QStringList MainWindow::consoleVerbs() {
    QStringList verbs;
    for (const rllc::VerbSpec& spec : rllc::verbTable()) {
        // The operator types commands after login; AUTH belongs to the handshake.
        if (spec.direction == rllc::Direction::ServerToClient || spec.before_auth) continue;
        verbs << QString::fromLatin1(spec.verb.data(), static_cast<qsizetype>(spec.verb.size()));
    }
    verbs.sort();
    return verbs;
}

MainWindow::MainWindow(Link& link, QWidget* parent) : QMainWindow(parent), link_(link) {
    indicator_ = new widgets::ConnectionIndicator(this);
    telemetry_ = new TelemetryPanel(this);
    log_ = new widgets::MessageLogView(this);
    console_ = new widgets::RllcConsole(this);
    console_->setVerbs(consoleVerbs());

    auto* upper = new QWidget(this);
    auto* upper_layout = new QVBoxLayout(upper);
    upper_layout->addWidget(indicator_);
    upper_layout->addWidget(telemetry_);
    upper_layout->addStretch(1);

    lower_ = new QSplitter(Qt::Horizontal, this);
    lower_->addWidget(log_);
    lower_->addWidget(console_);
    lower_->setObjectName(QStringLiteral("lowerSplitter"));
    vertical_ = new QSplitter(Qt::Vertical, this);
    vertical_->addWidget(upper);
    vertical_->addWidget(lower_);
    vertical_->setObjectName(QStringLiteral("verticalSplitter"));
    setCentralWidget(vertical_);

    QMenu* menu = menuBar()->addMenu(tr("&Connection"));
    menu->addAction(tr("&Connect…"), this, &MainWindow::connectDialog);
    menu->addAction(tr("&Disconnect"), this, [this] { link_.close(); });
    menu->addSeparator();
    menu->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    status_label_ = new QLabel(this);
    statusBar()->addWidget(status_label_, 1);

    using widgets::RllcConsole;
    connect(&link_, &Link::lineReceived, this, [this](const QString& line) {
        console_->appendLine(RllcConsole::Direction::Rx, line);
    });
    connect(&link_, &Link::lineSent, this, [this](const QString& line) {
        console_->appendLine(RllcConsole::Direction::Tx, line);
    });
    connect(&link_, &Link::statusChanged, this, &MainWindow::onStatus);
    connect(&link_, &Link::telemetryReceived, telemetry_, &TelemetryPanel::setTelemetry);
    connect(&link_, &Link::messageReceived, this,
            [this](rllc::Level level, const QString& source, const QString& text) {
                log_->addMessage(toWidget(level), source, text);
            });
    connect(&link_, &Link::problem, this,
            [this](const QString& text) { report(rllc::Level::Warning, text); });
    connect(console_, &RllcConsole::commandEntered, this, &MainWindow::onCommand);

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    vertical_->restoreState(settings.value(QStringLiteral("window/vertical")).toByteArray());
    lower_->restoreState(settings.value(QStringLiteral("window/lower")).toByteArray());
    if (settings.value(QStringLiteral("window/geometry")).isNull()) resize(1100, 750);
    onStatus(link_.status());
}

MainWindow::~MainWindow() = default;

void MainWindow::report(rllc::Level level, const QString& text) {
    log_->addMessage(toWidget(level), QStringLiteral("Station"), text);
}

void MainWindow::onStatus(const LinkStatus& status) {
    QString detail;
    if (status.state == LinkStatus::State::Connected && status.role) {
        detail = roleName(*status.role);
    } else if (status.state == LinkStatus::State::Reconnecting ||
               status.state == LinkStatus::State::Failed) {
        detail = status.reason;
    }
    indicator_->setState(toWidget(status.state), detail, status.retry_in_ms);
    status_label_->setText(indicator_->text());
    if (status.state == LinkStatus::State::Connected) {
        role_ = status.role;
    } else {
        role_.reset();
        if (status.state != LinkStatus::State::Authenticating) telemetry_->clear();
    }
    if (status.state == LinkStatus::State::Reconnecting ||
        status.state == LinkStatus::State::Failed) {
        report(status.auth_failed ? rllc::Level::Error : rllc::Level::Warning,
               tr("%1: %2").arg(describe(status.state), status.reason));
    }
    updateTitle();
}

void MainWindow::updateTitle() {
    setWindowTitle(role_ ? tr("Kestrel station — %1").arg(roleName(*role_))
                         : tr("Kestrel station — not connected"));
}

void MainWindow::onCommand(const QString& command) {
    if (!link_.send(command)) {
        console_->appendLine(widgets::RllcConsole::Direction::Local,
                             tr("not sent (not connected): %1").arg(command));
    }
}

void MainWindow::connectDialog() {
    QSettings settings;
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Connect to kestrel-onboard"));
    auto* address = new QLineEdit(
        settings.value(QStringLiteral("connect/address"), QStringLiteral("127.0.0.1:1300"))
            .toString(),
        &dialog);
    auto* key =
        new QLineEdit(settings.value(QStringLiteral("connect/keyFile")).toString(), &dialog);
    auto* browse = new QPushButton(tr("Browse…"), &dialog);
    connect(browse, &QPushButton::clicked, &dialog, [&] {
        const QString f = QFileDialog::getOpenFileName(&dialog, tr("RLLC key file"), key->text());
        if (!f.isEmpty()) key->setText(f);
    });
    auto* key_row = new QHBoxLayout;
    key_row->addWidget(key, 1);
    key_row->addWidget(browse);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("Address (host:port)"), address);
    form->addRow(tr("Key file"), key_row);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) return;

    QString error;
    const auto hp = parseHostPort(address->text().trimmed(), &error);
    if (!hp) {
        QMessageBox::warning(this, tr("Connect"), error);
        return;
    }
    const rllc::KeyFileResult k = rllc::loadKeyFile(key->text().toStdString(), false);
    if (!k.ok) {
        QMessageBox::warning(this, tr("Connect"), QString::fromStdString(k.error));
        return;
    }
    settings.setValue(QStringLiteral("connect/address"), address->text().trimmed());
    settings.setValue(QStringLiteral("connect/keyFile"), key->text());
    link_.open(Endpoint{hp->host, hp->port, QString::fromStdString(k.key)});
}

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/vertical"), vertical_->saveState());
    settings.setValue(QStringLiteral("window/lower"), lower_->saveState());
    event->accept();
}

}  // namespace kestrel::station
