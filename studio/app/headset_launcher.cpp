#include "headset_launcher.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>

namespace mrc::studio {

HeadsetLauncher::HeadsetLauncher(QObject* parent) : QObject(parent) {
    // The session's socket: only this user may connect to it, and only the process we start does.
    server_.setSocketOptions(QLocalServer::UserAccessOption);
    server_.setMaxPendingConnections(1);
    connect(&server_, &QLocalServer::newConnection, this, [this] {
        QLocalSocket* socket = server_.nextPendingConnection();
        if (!socket) return;
        if (socket_) socket_->deleteLater();
        socket_ = socket;
        connect(socket, &QLocalSocket::readyRead, this, &HeadsetLauncher::readSocket);
        connect(socket, &QLocalSocket::disconnected, socket, &QObject::deleteLater);
    });
    process_.setProcessChannelMode(QProcess::SeparateChannels);
    connect(&process_, &QProcess::readyReadStandardOutput, this, &HeadsetLauncher::readOutput);
    connect(&process_, &QProcess::readyReadStandardError, this, [this] {
        // The last line mrcompare-xr wrote to stderr says why when it fails.
        const QStringList lines = QString::fromUtf8(process_.readAllStandardError()).split('\n', Qt::SkipEmptyParts);
        if (!lines.isEmpty()) last_error_ = lines.last().trimmed();
    });
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error == QProcess::FailedToStart) setState(State::Ended, tr("Headset: mrcompare-xr did not start (%1)").arg(process_.errorString()));
    });
    connect(&process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
        readOutput();
        QString reason;
        if (status == QProcess::CrashExit && !stop_requested_) reason = tr("the headset process crashed; the studio goes on");
        else if (!ended_reason_.isEmpty()) reason = ended_reason_;
        else if (!last_error_.isEmpty()) reason = last_error_;
        else reason = code == 0 ? tr("the session ended") : tr("mrcompare-xr exited with status %1").arg(code);
        setState(State::Ended, tr("Headset: ended: %1").arg(reason));
    });
}

HeadsetLauncher::~HeadsetLauncher() {
    if (process_.state() != QProcess::NotRunning) {
        stop();
        if (!process_.waitForFinished(3000)) process_.kill();
        process_.waitForFinished(1000);
    }
}

QString HeadsetLauncher::program() {
    const QString path = QDir(QCoreApplication::applicationDirPath()).filePath("mrcompare-xr");
    return QFileInfo(path).isExecutable() ? path : QString();
}

bool HeadsetLauncher::runtimeActive(QString* runtime_name) {
    const QString xr = program();
    if (xr.isEmpty()) return false;
    QProcess probe;
    probe.start(xr, {"--json"});
    if (!probe.waitForFinished(10000)) {
        probe.kill();
        return false;
    }
    const QJsonObject j = QJsonDocument::fromJson(probe.readAllStandardOutput()).object();
    if (runtime_name) *runtime_name = j.value("runtime_name").toString();
    return j.value("runtime_available").toBool();
}

bool HeadsetLauncher::start(const QString& project_path, bool simulator, const QString& world, const QString& viewpoints) {
    if (isActive()) return false;
    study_session_ = false;
    QStringList arguments = {project_path};
    if (!viewpoints.isEmpty()) arguments << "--viewpoints" << viewpoints;
    return startWith(arguments, simulator, world);
}

bool HeadsetLauncher::startStudy(const QString& study_path, const QString& participant, const QString& room, const QString& language,
                                 bool simulator, const QString& world) {
    if (isActive()) return false;
    study_session_ = true;
    return startWith({"--study", study_path, "--participant", participant, "--room", room, "--language", language}, simulator, world);
}

bool HeadsetLauncher::startWith(QStringList arguments, bool simulator, const QString& world) {
    if (isActive()) return false;
    const QString xr = program();
    if (xr.isEmpty()) {
        setState(State::Ended, tr("Headset: mrcompare-xr is not installed beside the studio"));
        return false;
    }
    if (simulator) {
        arguments << "--simulator";
        if (!world.isEmpty()) arguments << "--world" << world;
    }
    ended_reason_.clear();
    last_error_.clear();
    last_pose_ = {};
    stop_requested_ = false;
    if (!server_.isListening()) {
        const QString name = QStringLiteral("mrcompare-headset-%1-%2").arg(QCoreApplication::applicationPid()).arg(reinterpret_cast<quintptr>(this));
        QLocalServer::removeServer(name);
        if (!server_.listen(name)) last_error_ = tr("no line to the headset session (%1): it runs without one").arg(server_.errorString());
    }
    if (server_.isListening()) arguments << "--studio-socket" << server_.fullServerName();
    setState(State::Starting, tr("Headset: looking for the runtime and the headset..."));
    process_.start(xr, arguments);
    return true;
}

void HeadsetLauncher::stop() {
    if (process_.state() == QProcess::NotRunning) return;
    stop_requested_ = true;
    // Over the session's own line first: it works wherever the socket does (on Windows a
    // terminate() only reaches processes with a window). SIGTERM as well, for a session without
    // the line; mrcompare-xr ends the session the same way for either (xrRequestExitSession).
    if (linked()) sendCommand({{"command", "stop"}});
    process_.terminate();
}

void HeadsetLauncher::sendCommand(const QJsonObject& command) {
    if (!linked()) return;
    socket_->write(QJsonDocument(command).toJson(QJsonDocument::Compact) + '\n');
    socket_->flush();
}

void HeadsetLauncher::readSocket() {
    while (socket_ && socket_->canReadLine()) {
        const QJsonObject event = QJsonDocument::fromJson(socket_->readLine()).object();
        if (event.isEmpty()) continue;
        const QString kind = event.value("kind").toString();
        if (kind == "pose") last_pose_ = event;
        else if (kind == "end") ended_reason_ = event.value("reason").toString();
        emit sessionEvent(event);
    }
}

void HeadsetLauncher::setState(State state, const QString& message) {
    state_ = state;
    message_ = message;
    emit stateChanged();
}

void HeadsetLauncher::readOutput() {
    while (process_.canReadLine()) {
        const QString line = QString::fromUtf8(process_.readLine()).trimmed();
        // What mrcompare-xr prints at each step (xr/src/main.cpp, headset_program.cpp).
        if (line.startsWith("Waiting for the headset")) setState(State::Starting, tr("Headset: waiting for the headset (put it on)"));
        else if (line.startsWith("Showing ")) setState(State::Running, tr("Headset: running (%1)").arg(line.mid(8).section(';', 0, 0)));
        else if (line.startsWith("Session ended: ")) ended_reason_ = line.mid(15);
        else if (line.startsWith("mrcompare-xr: ")) last_error_ = line.mid(14);
    }
}

}  // namespace mrc::studio
