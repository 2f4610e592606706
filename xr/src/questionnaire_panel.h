// The in-headset questionnaire panel: a page per item, drawn with QPainter into an image that
// the headset shows as a quad in the room, about 1 m in front of the participant, operated with
// the right controller's ray and trigger. Items rated per reconstruction follow the paper's
// comparative procedure: the page rates the reconstruction being shown, the participant may
// switch between reconstructions (A / B, or the letters on the panel) before answering, and may
// go back to any earlier page and change an answer.
//
// Free of OpenXR: the headset program feeds it the ray and the clicks and shows its image.
#pragma once

#include "mrc/study/questionnaire.h"

#include <Eigen/Geometry>
#include <QImage>
#include <QRectF>

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace mrc::xr {

struct PanelPage {
    const study::Questionnaire* questionnaire = nullptr;
    const study::Item* item = nullptr;
};

class QuestionnairePanel {
public:
    static constexpr int kWidthPx = 1024, kHeightPx = 640;
    static constexpr double kWidthM = 0.8, kHeightM = 0.5;  // at 1 m: 44 x 28 degrees, 23 px per degree
    static constexpr double kDistanceM = 1.0;

    // conditions: the room's conditions in presentation order, shown as A, B, ... (never their
    // names: the participant does not know which method made which reconstruction).
    QuestionnairePanel(std::vector<PanelPage> pages, std::vector<std::string> conditions, std::string language);

    // (condition or "", questionnaire, item) -> value: the participant's current answers here.
    using AnswerMap = std::map<std::tuple<std::string, std::string, std::string>, double>;
    void setAnswers(AnswerMap answers);
    void setShown(std::size_t condition_index);  // which reconstruction the headset shows
    // Opens on the first page with an unanswered item, facing the head (turned about +y only).
    void open(const Eigen::Isometry3d& head_in_stage);
    void close() { open_ = false; }
    bool isOpen() const { return open_; }
    const Eigen::Isometry3d& pose() const { return pose_; }  // the panel's centre in STAGE; +z faces the viewer

    // The controller's ray in STAGE; false when it misses the panel.
    bool point(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

    struct Action {
        enum Kind { None, Answer, Show } kind = None;
        std::string condition, questionnaire, item;  // Answer
        double value = 0;
        std::size_t show = 0;  // Show: the condition index to show
    };
    Action click();  // the trigger at the current ray
    // The answer is stored: it shows as chosen, and a per-room page moves on to the next.
    void answered(const Action& answer);
    // An answer being stored: its button is outlined until answered() (or nullopt: not stored).
    void setSaving(std::optional<Action> answer);

    bool dirty() const { return dirty_; }
    QImage render();  // clears dirty; RGBA8888, premultiplied, top row first
    std::size_t page() const { return page_; }
    std::size_t pageCount() const { return pages_.size(); }
    const PanelPage& currentPage() const { return pages_[page_]; }

    // Layout in panel pixels (x right, y down), for drawing, hit tests and scripted tests.
    static QRectF valueButton(int index, int points);
    static QRectF backButton();
    static QRectF nextButton();
    static QRectF letterButton(std::size_t index, std::size_t count);
    // A panel pixel as a point in STAGE, for a panel at `pose`.
    static Eigen::Vector3d pixelInStage(const Eigen::Isometry3d& pose, double x_px, double y_px);

private:
    bool perReconstruction() const;
    std::optional<double> answerOf(const std::string& condition) const;
    bool pageComplete(std::size_t page) const;
    std::vector<PanelPage> pages_;
    std::vector<std::string> conditions_;
    std::string language_;
    AnswerMap answers_;
    std::size_t page_ = 0, shown_ = 0;
    bool open_ = false, dirty_ = true;
    Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
    std::optional<Eigen::Vector2d> cursor_;  // panel pixels
    std::optional<Action> saving_;
};

}  // namespace mrc::xr
