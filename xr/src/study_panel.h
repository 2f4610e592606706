// The questionnaire panel in the headset: the panel's pages (questionnaire_panel.h) shown as a
// quad in the room (panel_layer.h), pointed at with the right controller, answers stored in the
// study (study_session.h) and written to the session log (and so to the studio's console).
// The database is used on a worker thread (study_answers.h): an answer shows as chosen once it is
// stored, and clicks made while it is being stored wait their turn, in order.
#pragma once

#include "panel_layer.h"
#include "questionnaire_panel.h"
#include "session_log.h"
#include "study_answers.h"
#include "study_session.h"

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace mrc::xr {

class StudyPanel {
public:
    // In the application's GL context, with the session running; throws std::runtime_error.
    StudyPanel(StudySession& study, XrSession session, XrSpace world, const std::string& language, SessionLog& log,
               std::function<void(const std::string&)> problem);
    ~StudyPanel();  // finishes the save in flight and logs it
    bool hasPages() const { return panel_.pageCount() > 0; }
    bool isOpen() const { return panel_.isOpen(); }
    void setOpen(bool open, const Eigen::Isometry3d& head, const std::string& by);
    // Once a frame, open or not: collects what the database worker finished and keeps the
    // answers the experimenter types at the console current (read every second).
    void poll();
    // Once a frame while open: the pointer's ray (nullopt when the hand is not tracked), whether the trigger
    // went down, the reconstruction shown. Returns one to show when the participant picked it.
    std::optional<std::size_t> update(const std::optional<Eigen::Isometry3d>& pointer, bool select, std::size_t shown);
    const XrCompositionLayerBaseHeader* layer() const;  // nullptr while closed

private:
    struct Ray {
        Eigen::Vector3d origin, direction;
    };
    std::optional<std::size_t> click(const Ray& ray);
    void collect(StudyAnswers::Outcome outcome);
    StudySession& study_;
    StudyAnswers answers_;
    QuestionnairePanel panel_;
    PanelLayer layer_;
    SessionLog& log_;
    std::function<void(const std::string&)> problem_;
    std::chrono::steady_clock::time_point last_read_{};
    std::deque<Ray> held_clicks_;  // made while the database was busy, replayed in order
    std::optional<std::size_t> pick_;  // a replayed click's reconstruction, returned by the next update()
};

}  // namespace mrc::xr
