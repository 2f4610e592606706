// "Open in headset": the studio's side of the headset mode. It starts `mrcompare-xr` beside the
// studio's own binary as a child process with a project file, follows what it prints into a state
// the status bar shows (looking for a runtime / running / ended, with the reason), and stops it
// on request (SIGTERM: the session ends as leaving it in the headset would). Either process
// crashing leaves the other running and the launcher says so.
#pragma once

#include <QJsonObject>
#include <QLocalServer>
#include <QLocalSocket>
#include <QObject>
#include <QPointer>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace mrc::studio {

class HeadsetLauncher : public QObject {
    Q_OBJECT
public:
    explicit HeadsetLauncher(QObject* parent = nullptr);
    ~HeadsetLauncher() override;  // stops a running session and waits for it briefly

    enum class State { Idle, Starting, Running, Ended };
    State state() const { return state_; }
    bool isActive() const { return state_ == State::Starting || state_ == State::Running; }
    QString message() const { return message_; }  // what the status bar shows
    qint64 processId() const { return process_.processId(); }  // 0 when none runs

    static QString program();  // mrcompare-xr next to this executable ("" when it is not there)
    // Asks `mrcompare-xr --json` whether an OpenXR runtime is active (blocks up to 10 s).
    static bool runtimeActive(QString* runtime_name = nullptr);

    // simulator: run in MR-Compare's headset simulator, its real world being `world` (the scan).
    // viewpoints: the file evaluation viewpoints go into (empty: mrcompare-xr's default).
    bool start(const QString& project_path, bool simulator, const QString& world, const QString& viewpoints = {});
    // A participant's study session in a room (mrcompare-xr --study); language: the panel's.
    bool startStudy(const QString& study_path, const QString& participant, const QString& room, const QString& language, bool simulator,
                    const QString& world);
    void stop();
    // What the running session shows: a project (Open in headset) or a participant's study session.
    bool isStudySession() const { return study_session_; }

    // The session's own line to the studio (xr/src/studio_link.h): what it reports and commands to it.
    bool linked() const { return socket_ && socket_->state() == QLocalSocket::ConnectedState; }
    QJsonObject lastPose() const { return last_pose_; }  // the latest 10 Hz pose report (eyes, hand, slider)
    void sendCommand(const QJsonObject& command);  // {"command": "show", "index": 1}, "next", "mode", "invert", "viewpoint", "stop"

signals:
    void stateChanged();
    void sessionEvent(const QJsonObject& event);  // every line the session reports (the study records them)

private:
    bool startWith(QStringList arguments, bool simulator, const QString& world);
    void setState(State state, const QString& message);
    void readOutput();
    void readSocket();
    QProcess process_;
    QLocalServer server_;
    QPointer<QLocalSocket> socket_;
    QJsonObject last_pose_;
    State state_ = State::Idle;
    QString message_, ended_reason_, last_error_;
    bool stop_requested_ = false;
    bool study_session_ = false;
};

}  // namespace mrc::studio
