#include "study_panel.h"

namespace mrc::xr {

namespace {
constexpr auto kReadEvery = std::chrono::seconds(1);
constexpr std::size_t kMaxHeldClicks = 16;  // a participant clicking on through a long wait
}  // namespace

StudyPanel::StudyPanel(StudySession& study, XrSession session, XrSpace world, const std::string& language, SessionLog& log,
                       std::function<void(const std::string&)> problem)
    : study_(study), answers_(study), panel_(study.panelPages(), study.conditions(), language),
      layer_(session, world, QuestionnairePanel::kWidthPx, QuestionnairePanel::kHeightPx, static_cast<float>(QuestionnairePanel::kWidthM),
             static_cast<float>(QuestionnairePanel::kHeightM)),
      log_(log), problem_(std::move(problem)) {
    // The answers already given (an earlier session, the console), before the panel first opens.
    try {
        panel_.setAnswers(study_.currentAnswers());
    } catch (const std::exception& e) {
        problem_(std::string("the study database cannot be read: ") + e.what());
    }
    last_read_ = std::chrono::steady_clock::now();
}

StudyPanel::~StudyPanel() {
    if (auto outcome = answers_.finish()) collect(std::move(*outcome));
}

void StudyPanel::setOpen(bool open, const Eigen::Isometry3d& head, const std::string& by) {
    if (open == panel_.isOpen() || (open && !hasPages())) return;
    if (open) {
        panel_.open(head);  // on the first unanswered page of the answers read last (at most a second ago)
        layer_.setPose(panel_.pose());
    } else {
        panel_.close();
        held_clicks_.clear();
    }
    nlohmann::json line = {{"kind", "panel"}, {"open", open}, {"by", by}};
    if (open) line["page"] = panel_.page();
    log_.write(line);
}

void StudyPanel::collect(StudyAnswers::Outcome outcome) {
    using Outcome = StudyAnswers::Outcome;
    switch (outcome.kind) {
    case Outcome::Saved: {
        const QuestionnairePanel::Action& action = outcome.answer;
        panel_.answered(action);
        log_.write({{"kind", "answer"}, {"answer_id", outcome.saved.id}, {"condition", action.condition}, {"questionnaire", action.questionnaire},
                    {"item", action.item}, {"value", action.value},
                    {"replaces", outcome.saved.replaces ? nlohmann::json(outcome.saved.replaces) : nullptr}, {"device", "headset"}});
        break;
    }
    case Outcome::NotSaved:
        problem_("the answer was not saved: " + outcome.error);
        break;
    case Outcome::Answers:
        panel_.setAnswers(std::move(outcome.answers));
        break;
    case Outcome::NotRead:
        problem_("the study database cannot be read: " + outcome.error);
        break;
    }
    panel_.setSaving(std::nullopt);
}

void StudyPanel::poll() {
    if (auto outcome = answers_.poll()) collect(std::move(*outcome));
    // Clicks held while the database was busy, in order; one that saves makes the rest wait again.
    while (!answers_.busy() && !held_clicks_.empty() && panel_.isOpen()) {
        const Ray ray = held_clicks_.front();
        held_clicks_.pop_front();
        if (const auto picked = click(ray)) pick_ = picked;  // a later click that picks nothing keeps it
    }
    if (!answers_.busy() && held_clicks_.empty() && std::chrono::steady_clock::now() - last_read_ > kReadEvery) {
        answers_.read();  // answers the experimenter typed at the console meanwhile
        last_read_ = std::chrono::steady_clock::now();
    }
}

std::optional<std::size_t> StudyPanel::click(const Ray& ray) {
    panel_.point(ray.origin, ray.direction);
    const std::size_t page_before = panel_.page();
    const QuestionnairePanel::Action action = panel_.click();
    std::optional<std::size_t> show;
    if (action.kind == QuestionnairePanel::Action::Answer) {
        answers_.save(action);
        panel_.setSaving(action);
    } else if (action.kind == QuestionnairePanel::Action::Show) {
        show = action.show;
        panel_.setShown(action.show);  // a held click after this one rates the reconstruction it shows
    }
    if (panel_.page() != page_before) log_.write({{"kind", "panel"}, {"open", true}, {"page", panel_.page()}});
    return show;
}

std::optional<std::size_t> StudyPanel::update(const std::optional<Eigen::Isometry3d>& pointer, bool select, std::size_t shown) {
    std::optional<std::size_t> show = std::exchange(pick_, std::nullopt);  // a held click replayed by poll()
    if (!panel_.isOpen()) return show;
    panel_.setShown(shown);
    const Ray ray = pointer ? Ray{pointer->translation(), pointer->linear() * Eigen::Vector3d(0, 0, -1)} : Ray{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    if (select && pointer) {
        if (answers_.busy() || !held_clicks_.empty()) {
            if (held_clicks_.size() < kMaxHeldClicks) held_clicks_.push_back(ray);
        } else if (const auto picked = click(ray)) {
            show = picked;
        }
    }
    panel_.point(ray.origin, ray.direction);
    if (panel_.dirty()) layer_.upload(panel_.render());
    return show;
}

const XrCompositionLayerBaseHeader* StudyPanel::layer() const { return panel_.isOpen() ? layer_.layer() : nullptr; }

}  // namespace mrc::xr
