#include "study_panel.h"

namespace mrc::xr {

StudyPanel::StudyPanel(StudySession& study, XrSession session, XrSpace world, const std::string& language, SessionLog& log,
                       std::function<void(const std::string&)> problem)
    : study_(study), panel_(study.panelPages(), study.conditions(), language),
      layer_(session, world, QuestionnairePanel::kWidthPx, QuestionnairePanel::kHeightPx, static_cast<float>(QuestionnairePanel::kWidthM),
             static_cast<float>(QuestionnairePanel::kHeightM)),
      log_(log), problem_(std::move(problem)) {}

void StudyPanel::setOpen(bool open, const Eigen::Isometry3d& head, const std::string& by) {
    if (open == panel_.isOpen() || (open && !hasPages())) return;
    if (open) {
        panel_.setAnswers(study_.currentAnswers());
        last_refresh_ = std::chrono::steady_clock::now();
        panel_.open(head);
        layer_.setPose(panel_.pose());
    } else {
        panel_.close();
    }
    nlohmann::json line = {{"kind", "panel"}, {"open", open}, {"by", by}};
    if (open) line["page"] = panel_.page();
    log_.write(line);
}

std::optional<std::size_t> StudyPanel::update(const std::optional<Eigen::Isometry3d>& pointer, bool select, std::size_t shown) {
    if (!panel_.isOpen()) return std::nullopt;
    panel_.setShown(shown);
    // Answers the experimenter typed at the console meanwhile.
    if (std::chrono::steady_clock::now() - last_refresh_ > std::chrono::seconds(1)) {
        try {
            panel_.setAnswers(study_.currentAnswers());
        } catch (const std::exception& e) {
            problem_(std::string("the study database cannot be read: ") + e.what());
        }
        last_refresh_ = std::chrono::steady_clock::now();
    }
    if (pointer) panel_.point(pointer->translation(), pointer->linear() * Eigen::Vector3d(0, 0, -1));
    else panel_.point(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    std::optional<std::size_t> show;
    if (select) {
        const std::size_t page_before = panel_.page();
        const QuestionnairePanel::Action action = panel_.click();
        if (action.kind == QuestionnairePanel::Action::Answer) {
            try {
                const study::Answer saved = study_.record(action);  // on disk when it returns
                panel_.answered(action);
                log_.write({{"kind", "answer"}, {"answer_id", saved.id}, {"condition", action.condition}, {"questionnaire", action.questionnaire},
                            {"item", action.item}, {"value", action.value}, {"replaces", saved.replaces ? nlohmann::json(saved.replaces) : nullptr},
                            {"device", "headset"}});
            } catch (const std::exception& e) {
                problem_(std::string("the answer was not saved: ") + e.what());
            }
        } else if (action.kind == QuestionnairePanel::Action::Show) {
            show = action.show;
        }
        if (panel_.page() != page_before) log_.write({{"kind", "panel"}, {"open", true}, {"page", panel_.page()}});
    }
    if (panel_.dirty()) layer_.upload(panel_.render());
    return show;
}

const XrCompositionLayerBaseHeader* StudyPanel::layer() const { return panel_.isOpen() ? layer_.layer() : nullptr; }

}  // namespace mrc::xr
