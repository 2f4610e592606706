#include "study_session.h"

#include "mrc/util/error.h"

#include <algorithm>
#include <filesystem>

namespace mrc::xr {

namespace fs = std::filesystem;

StudySession::StudySession(const std::string& study_path, std::string participant, std::string room)
    : path_(study_path), participant_(std::move(participant)), room_(std::move(room)), db_(std::make_unique<study::StudyDatabase>(study_path)) {
    const study::StudyPlan& plan = db_->plan();
    const study::Participant* p = plan.participant(participant_);
    if (!p) throw ParameterError(study_path + ": participant '" + participant_ + "' is not in the study's plan");
    const study::RoomVisit* visit = p->visit(room_);
    if (!visit) throw ParameterError(study_path + ": participant " + participant_ + " does not visit room '" + room_ + "'");
    if (plan.room(room_)->project.empty())
        throw ParameterError(study_path + ": room " + room_ + " has no project, so the headset has nothing to show (answers go in at the console)");
    conditions_ = visit->conditions;
    questionnaires_ = db_->questionnaires();
}

Content StudySession::loadContent() const {
    const study::Room& room = *db_->plan().room(room_);
    Content all = loadProjectContent(room.project);
    Content ordered;
    ordered.scan = all.scan;
    ordered.problems = all.problems;
    ordered.anchor_uuid = all.anchor_uuid;
    for (std::size_t k = 0; k < conditions_.size(); ++k) {
        const std::string& asset = room.assets.at(conditions_[k]);
        auto it = std::find_if(all.reconstructions.begin(), all.reconstructions.end(), [&](const ContentItem& i) { return study::sameAssetFile(i.path, asset); });
        if (it == all.reconstructions.end())
            throw FileError(room.project, "condition " + conditions_[k] + "'s reconstruction " + asset + " is not shown by this project (or could not be read)");
        ContentItem item = *it;
        item.name = std::string(1, static_cast<char>('A' + k));  // blind: a letter, not the method's name
        ordered.reconstructions.push_back(item);
    }
    return ordered;
}

std::string StudySession::scanFile() const { return projectScanFile(db_->plan().room(room_)->project); }

std::string StudySession::defaultLogPath() const {
    const fs::path study = fs::absolute(path_);
    std::string stamp = study::utcNow();
    for (char& c : stamp)
        if (c == ':') c = '-';
    return (study.parent_path() / (study.stem().string() + "-logs") / (participant_ + "-" + room_ + "-" + stamp + ".jsonl")).string();
}

void StudySession::begin(const std::string& log_path) { session_ = db_->beginSession(participant_, room_, fs::absolute(log_path).string()); }

void StudySession::end(const std::string& reason) {
    if (session_) db_->endSession(session_, reason);
    session_ = 0;
}

std::vector<PanelPage> StudySession::panelPages() const {
    std::vector<PanelPage> pages;
    for (const study::Questionnaire& q : questionnaires_) {
        if (q.rated == study::Rated::PerReconstruction && !db_->plan().headset_rates_reconstructions) continue;
        for (const study::Item& item : q.items) pages.push_back({&q, &item});
    }
    // Per-reconstruction pages first (they are asked while comparing), then the per-room ones.
    std::stable_partition(pages.begin(), pages.end(), [](const PanelPage& p) { return p.questionnaire->rated == study::Rated::PerReconstruction; });
    return pages;
}

QuestionnairePanel::AnswerMap StudySession::currentAnswers() {
    QuestionnairePanel::AnswerMap map;
    for (const study::Answer& a : db_->currentAnswers(participant_, room_)) map[{a.key.condition, a.key.questionnaire, a.key.item}] = a.value;
    return map;
}

study::Answer StudySession::record(const QuestionnairePanel::Action& a) {
    return db_->record({participant_, room_, a.condition, a.questionnaire, a.item}, a.value, "headset");
}

}  // namespace mrc::xr
