#include "questionnaire_panel.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace mrc::xr {

namespace {

constexpr double kMarginPx = 32;
constexpr double kGapPx = 4;
const QColor kBackground(20, 22, 28, 235);
const QColor kText(240, 240, 240);
const QColor kDim(165, 170, 180);
const QColor kButton(52, 56, 68);
const QColor kHover(84, 92, 112);
const QColor kChosen(46, 130, 220);
const QColor kAccent(255, 196, 0);

QString q(const std::string& s) { return QString::fromStdString(s); }

QString shownValue(const study::Scale& scale, double value) {
    const double shown = value + scale.display_offset;
    QString text = QString::number(shown, 'g', 6);
    if (scale.display_offset != 0 && shown > 0) text.prepend('+');
    return text;
}

QFont font(double pixels, bool bold = false) {
    QFont f;
    f.setPixelSize(static_cast<int>(pixels));
    f.setBold(bold);
    return f;
}

}  // namespace

QuestionnairePanel::QuestionnairePanel(std::vector<PanelPage> pages, std::vector<std::string> conditions, std::string language)
    : pages_(std::move(pages)), conditions_(std::move(conditions)), language_(std::move(language)) {}

QRectF QuestionnairePanel::valueButton(int index, int points) {
    const double width = (kWidthPx - 2 * kMarginPx - kGapPx * (points - 1)) / points;
    return {kMarginPx + index * (width + kGapPx), 320, width, 80};
}
QRectF QuestionnairePanel::backButton() { return {kMarginPx, 548, 200, 64}; }
QRectF QuestionnairePanel::nextButton() { return {kWidthPx - kMarginPx - 200, 548, 200, 64}; }
QRectF QuestionnairePanel::letterButton(std::size_t index, std::size_t count) {
    const double width = std::min(150.0, (kWidthPx - 2 * kMarginPx - kGapPx * (count - 1)) / std::max<std::size_t>(count, 1));
    return {kMarginPx + index * (width + kGapPx), 76, width, 48};
}

Eigen::Vector3d QuestionnairePanel::pixelInStage(const Eigen::Isometry3d& pose, double x_px, double y_px) {
    const Eigen::Vector3d local((x_px / kWidthPx - 0.5) * kWidthM, (0.5 - y_px / kHeightPx) * kHeightM, 0.0);
    return pose * local;
}

void QuestionnairePanel::setAnswers(AnswerMap answers) {
    if (answers != answers_) dirty_ = true;
    answers_ = std::move(answers);
}

void QuestionnairePanel::setShown(std::size_t index) {
    if (index != shown_) dirty_ = true;
    shown_ = index;
}

bool QuestionnairePanel::perReconstruction() const {
    return !pages_.empty() && pages_[page_].questionnaire->rated == study::Rated::PerReconstruction;
}

std::optional<double> QuestionnairePanel::answerOf(const std::string& condition) const {
    const PanelPage& p = pages_[page_];
    auto it = answers_.find({condition, p.questionnaire->id, p.item->id});
    if (it == answers_.end()) return std::nullopt;
    return it->second;
}

bool QuestionnairePanel::pageComplete(std::size_t page) const {
    const PanelPage& p = pages_[page];
    if (p.questionnaire->rated == study::Rated::PerRoom) return answers_.count({"", p.questionnaire->id, p.item->id}) > 0;
    for (const auto& c : conditions_)
        if (!answers_.count({c, p.questionnaire->id, p.item->id})) return false;
    return true;
}

void QuestionnairePanel::open(const Eigen::Isometry3d& head) {
    // Ahead of the head, level, facing it: turned about +y only, at eye height.
    Eigen::Vector3d forward = head.linear() * Eigen::Vector3d(0, 0, -1);
    forward.y() = 0;
    if (forward.norm() < 1e-6) forward = {0, 0, -1};
    forward.normalize();
    const double yaw = std::atan2(-forward.x(), -forward.z());
    pose_ = Eigen::Translation3d(head.translation() + kDistanceM * forward) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY());
    page_ = 0;
    while (page_ + 1 < pages_.size() && pageComplete(page_)) ++page_;
    open_ = true;
    dirty_ = true;
}

bool QuestionnairePanel::point(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
    std::optional<Eigen::Vector2d> cursor;
    const Eigen::Vector3d normal = pose_.linear() * Eigen::Vector3d::UnitZ();
    const double facing = direction.dot(normal);
    if (open_ && facing < -1e-6) {
        const double t = (pose_.translation() - origin).dot(normal) / facing;
        if (t > 0) {
            const Eigen::Vector3d local = pose_.inverse() * (origin + t * direction);
            const double x = (local.x() / kWidthM + 0.5) * kWidthPx, y = (0.5 - local.y() / kHeightM) * kHeightPx;
            if (x >= 0 && x < kWidthPx && y >= 0 && y < kHeightPx) cursor = Eigen::Vector2d(x, y);
        }
    }
    const bool moved = cursor.has_value() != cursor_.has_value() || (cursor && (*cursor - *cursor_).norm() > 1.5);
    if (moved) {
        cursor_ = cursor;
        dirty_ = true;
    }
    return cursor.has_value();
}

QuestionnairePanel::Action QuestionnairePanel::click() {
    Action action;
    if (!open_ || !cursor_ || pages_.empty()) return action;
    const QPointF at(cursor_->x(), cursor_->y());
    const PanelPage& p = pages_[page_];
    const int points = p.questionnaire->scale.points();
    for (int k = 0; k < points; ++k)
        if (valueButton(k, points).contains(at)) {
            action.kind = Action::Answer;
            action.questionnaire = p.questionnaire->id;
            action.item = p.item->id;
            action.value = p.questionnaire->scale.value(k);
            if (perReconstruction()) {
                if (shown_ >= conditions_.size()) return {};
                action.condition = conditions_[shown_];
            }
            return action;
        }
    if (perReconstruction())
        for (std::size_t c = 0; c < conditions_.size(); ++c)
            if (letterButton(c, conditions_.size()).contains(at)) {
                action.kind = Action::Show;
                action.show = c;
                return action;
            }
    if (backButton().contains(at) && page_ > 0) {
        --page_;
        dirty_ = true;
    } else if (nextButton().contains(at) && page_ + 1 < pages_.size()) {
        ++page_;
        dirty_ = true;
    }
    return action;
}

void QuestionnairePanel::answered(const Action& a) {
    answers_[{a.condition, a.questionnaire, a.item}] = a.value;
    dirty_ = true;
    // A per-room item is one answer: on to the next page. A per-reconstruction one stays until
    // every reconstruction has its rating (the participant compares them on the same page).
    if (pageComplete(page_) && page_ + 1 < pages_.size() && (!perReconstruction() || conditions_.size() == 1)) ++page_;
}

void QuestionnairePanel::setSaving(std::optional<Action> answer) {
    saving_ = std::move(answer);
    dirty_ = true;
}

QImage QuestionnairePanel::render() {
    dirty_ = false;
    QImage image(kWidthPx, kHeightPx, QImage::Format_RGBA8888_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    QPainterPath frame;
    frame.addRoundedRect(QRectF(0, 0, kWidthPx, kHeightPx), 24, 24);
    painter.fillPath(frame, kBackground);
    if (pages_.empty()) return image;
    const PanelPage& p = pages_[page_];
    const study::Questionnaire& questionnaire = *p.questionnaire;
    const QPointF hover = cursor_ ? QPointF(cursor_->x(), cursor_->y()) : QPointF(-1, -1);
    auto button = [&](const QRectF& r, const QString& text, bool chosen, double text_px, bool enabled = true) {
        QPainterPath path;
        path.addRoundedRect(r, 10, 10);
        painter.fillPath(path, chosen ? kChosen : (enabled && r.contains(hover) ? kHover : kButton));
        painter.setPen(enabled ? kText : kDim);
        painter.setFont(font(text_px, chosen));
        painter.drawText(r.adjusted(4, 2, -4, -2), Qt::AlignCenter | Qt::TextWordWrap, text);
    };

    painter.setPen(kText);
    // The title in one line: a long one (German) gets a smaller font rather than being cut.
    const QRectF title_box(kMarginPx, 18, kWidthPx - 2 * kMarginPx - 150, 44);
    const QString title = q(questionnaire.title.in(language_));
    double title_px = 26;
    while (title_px > 16 && QFontMetricsF(font(title_px, true)).horizontalAdvance(title) > title_box.width()) title_px -= 1;
    painter.setFont(font(title_px, true));
    painter.drawText(title_box, Qt::AlignLeft | Qt::AlignVCenter, title);
    painter.setFont(font(24));
    painter.setPen(kDim);
    painter.drawText(QRectF(kWidthPx - kMarginPx - 150, 18, 150, 44), Qt::AlignRight | Qt::AlignVCenter,
                     QStringLiteral("%1 / %2%3").arg(page_ + 1).arg(pages_.size()).arg(pageComplete(page_) ? QStringLiteral("  \u2713") : QString()));

    double text_top = 80;
    if (perReconstruction()) {
        // The reconstructions by letter, with this item's rating of each; the one shown is framed.
        for (std::size_t c = 0; c < conditions_.size(); ++c) {
            const QRectF r = letterButton(c, conditions_.size());
            const auto value = answerOf(conditions_[c]);
            button(r, QStringLiteral("%1  %2").arg(QChar('A' + static_cast<int>(c))).arg(value ? shownValue(questionnaire.scale, *value) : QStringLiteral("\u2013")),
                   false, 24);
            if (c == shown_) {
                painter.setPen(QPen(kAccent, 4));
                painter.setBrush(Qt::NoBrush);
                painter.drawRoundedRect(r.adjusted(2, 2, -2, -2), 10, 10);
            }
        }
        text_top = 134;
    }
    painter.setPen(kDim);
    painter.setFont(font(20));
    const QString instructions = q(questionnaire.instructions.in(language_));
    // Up to two lines of instructions, then the item (up to three lines at 30 px).
    const QRectF instructions_box(kMarginPx, text_top, kWidthPx - 2 * kMarginPx, 52);
    const QRectF used = painter.boundingRect(instructions_box, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, instructions);
    painter.drawText(instructions_box, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, instructions);
    const double item_top = instructions.isEmpty() ? text_top : std::min(used.bottom(), instructions_box.bottom()) + 8;
    painter.setPen(kText);
    painter.setFont(font(30));
    painter.drawText(QRectF(kMarginPx, item_top, kWidthPx - 2 * kMarginPx, 314 - item_top), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                     q(p.item->text.in(language_)));

    const int points = questionnaire.scale.points();
    const auto& anchors = questionnaire.anchorsFor(*p.item);
    const bool anchors_on_buttons = points <= 3 && static_cast<int>(anchors.size()) == points;  // TLX weights: the two subscales
    const std::optional<double> chosen = perReconstruction() ? (shown_ < conditions_.size() ? answerOf(conditions_[shown_]) : std::nullopt)
                                                             : answerOf("");
    for (int k = 0; k < points; ++k) {
        const double value = questionnaire.scale.value(k);
        const QRectF r = valueButton(k, points);
        const QString label = anchors_on_buttons ? q(anchors.at(value).in(language_)) : shownValue(questionnaire.scale, value);
        button(r, label, chosen && std::abs(*chosen - value) < 1e-9, anchors_on_buttons ? 28 : (points > 11 ? 18 : 28));
        const bool saving_this = saving_ && saving_->questionnaire == questionnaire.id && saving_->item == p.item->id &&
                                 std::abs(saving_->value - value) < 1e-9 &&
                                 (!perReconstruction() || (shown_ < conditions_.size() && saving_->condition == conditions_[shown_]));
        if (saving_this) {  // being stored: outlined now, filled once it is on disk
            painter.setPen(QPen(kChosen, 5));
            painter.setBrush(Qt::NoBrush);
            painter.drawRoundedRect(r.adjusted(3, 3, -3, -3), 10, 10);
        }
    }
    if (!anchors_on_buttons) {
        painter.setPen(kDim);
        painter.setFont(font(20));
        for (const auto& [value, text] : anchors) {
            const int k = static_cast<int>(std::lround((value - questionnaire.scale.min) / questionnaire.scale.step));
            const QRectF r = valueButton(k, points);
            const double width = 190;
            const double left = std::clamp(r.center().x() - width / 2, kMarginPx, kWidthPx - kMarginPx - width);
            const Qt::Alignment align = k == 0 ? Qt::AlignLeft : (k == points - 1 ? Qt::AlignRight : Qt::AlignHCenter);
            painter.drawText(QRectF(left, 408, width, 80), align | Qt::AlignTop | Qt::TextWordWrap, q(text.in(language_)));
        }
    }
    button(backButton(), QStringLiteral("\u25C0"), false, 32, page_ > 0);
    button(nextButton(), QStringLiteral("\u25B6"), false, 32, page_ + 1 < pages_.size());
    // Progress: how many pages are complete.
    std::size_t complete = 0;
    for (std::size_t k = 0; k < pages_.size(); ++k) complete += pageComplete(k) ? 1 : 0;
    const QRectF bar(backButton().right() + 40, 572, nextButton().left() - backButton().right() - 80, 16);
    painter.fillRect(bar, kButton);
    painter.fillRect(QRectF(bar.left(), bar.top(), bar.width() * complete / std::max<std::size_t>(pages_.size(), 1), bar.height()), kChosen);
    if (cursor_) {
        painter.setPen(QPen(Qt::white, 3));
        painter.setBrush(QColor(255, 255, 255, 90));
        painter.drawEllipse(QPointF(cursor_->x(), cursor_->y()), 9, 9);
    }
    return image;
}

}  // namespace mrc::xr
