// The questionnaire panel in the headset: the panel's pages (questionnaire_panel.h) shown as a
// quad in the room (panel_layer.h), pointed at with the right controller, answers stored in the
// study (study_session.h) and written to the session log (and so to the studio's console).
#pragma once

#include "panel_layer.h"
#include "questionnaire_panel.h"
#include "session_log.h"
#include "study_session.h"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

namespace mrc::xr {

class StudyPanel {
public:
    // In the application's GL context, with the session running; throws std::runtime_error.
    StudyPanel(StudySession& study, XrSession session, XrSpace world, const std::string& language, SessionLog& log,
               std::function<void(const std::string&)> problem);
    bool hasPages() const { return panel_.pageCount() > 0; }
    bool isOpen() const { return panel_.isOpen(); }
    void setOpen(bool open, const Eigen::Isometry3d& head, const std::string& by);
    // Once a frame: the pointer's ray (nullopt when the hand is not tracked), whether the trigger
    // went down, the reconstruction shown. Returns one to show when the participant picked it.
    std::optional<std::size_t> update(const std::optional<Eigen::Isometry3d>& pointer, bool select, std::size_t shown);
    const XrCompositionLayerBaseHeader* layer() const;  // nullptr while closed

private:
    StudySession& study_;
    QuestionnairePanel panel_;
    PanelLayer layer_;
    SessionLog& log_;
    std::function<void(const std::string&)> problem_;
    std::chrono::steady_clock::time_point last_refresh_{};
};

}  // namespace mrc::xr
