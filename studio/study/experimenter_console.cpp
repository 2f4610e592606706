#include "study/experimenter_console.h"

#include "app/headset_launcher.h"
#include "study/answer_grid.h"

#include "mrc/study/progress.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace mrc::studio {

ExperimenterConsole::ExperimenterConsole(HeadsetLauncher* headset, QWidget* parent) : QWidget(parent), headset_(headset) {
    setObjectName("experimenter_console");
    auto* layout = new QVBoxLayout(this);
    auto* who = new QHBoxLayout;
    participant_label_ = new QLabel;
    participant_ = new QComboBox;
    participant_->setObjectName("console_participant");
    room_label_ = new QLabel;
    room_ = new QComboBox;
    room_->setObjectName("console_room");
    who->addWidget(participant_label_);
    who->addWidget(participant_, 1);
    who->addWidget(room_label_);
    who->addWidget(room_, 1);
    layout->addLayout(who);
    order_ = new QLabel;
    order_->setObjectName("console_order");
    order_->setWordWrap(true);
    layout->addWidget(order_);

    auto* headset_row = new QHBoxLayout;
    start_ = new QPushButton;
    start_->setObjectName("console_start");
    simulator_ = new QCheckBox;
    simulator_->setObjectName("console_simulator");
    headset_state_ = new QLabel;
    headset_state_->setObjectName("console_headset_state");
    headset_row->addWidget(start_);
    headset_row->addWidget(simulator_);
    headset_row->addWidget(headset_state_, 1);
    layout->addLayout(headset_row);
    auto* shows_row = new QHBoxLayout;
    shows_ = new QLabel;
    shows_->setObjectName("console_shows");
    QFont bold = shows_->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.3);
    shows_->setFont(bold);
    shows_row->addWidget(shows_, 1);
    show_buttons_ = new QHBoxLayout;
    shows_row->addLayout(show_buttons_);
    panel_ = new QPushButton;
    panel_->setObjectName("console_panel");
    shows_row->addWidget(panel_);
    layout->addLayout(shows_row);

    auto* questionnaire_row = new QHBoxLayout;
    questionnaire_label_ = new QLabel;
    questionnaire_ = new QComboBox;
    questionnaire_->setObjectName("console_questionnaire");
    next_unanswered_ = new QPushButton;
    next_unanswered_->setObjectName("console_next_unanswered");
    questionnaire_row->addWidget(questionnaire_label_);
    questionnaire_row->addWidget(questionnaire_, 1);
    questionnaire_row->addWidget(next_unanswered_);
    layout->addLayout(questionnaire_row);
    scale_ = new QLabel;
    scale_->setObjectName("console_scale");
    scale_->setWordWrap(true);
    layout->addWidget(scale_);
    grid_ = new AnswerGrid;
    layout->addWidget(grid_, 1);
    entry_ = new QLabel;
    entry_->setObjectName("console_entry");
    layout->addWidget(entry_);
    progress_ = new QProgressBar;
    progress_->setObjectName("console_progress");
    layout->addWidget(progress_);

    connect(participant_, &QComboBox::currentIndexChanged, this, [this] { rebuildRooms(); });
    connect(room_, &QComboBox::currentIndexChanged, this, [this] {
        rebuildConditionButtons();
        refresh();
    });
    connect(questionnaire_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
    connect(next_unanswered_, &QPushButton::clicked, this, [this] {
        // The first questionnaire with a gap, and the gap in it.
        if (!study_) return;
        const auto progress = study::progressOf(study_->plan(), study_->questionnaires(), last_answers_, participant_->currentText().toStdString(),
                                                room_->currentData().toString().toStdString());
        if (progress.missing.empty()) {
            emit message(tr("Everything in this room is answered"));
            return;
        }
        selectQuestionnaire(QString::fromStdString(progress.missing.front().questionnaire));
        grid_->moveToFirstUnanswered();
        grid_->setFocus();
    });
    connect(grid_, &AnswerGrid::entered, this, [this](const std::string& condition, const std::string& item, double value) {
        if (!study_) return;
        const std::string participant = participant_->currentText().toStdString(), room = room_->currentData().toString().toStdString();
        try {
            const study::Answer saved = study_->record({participant, room, condition, questionnaire_->currentData().toString().toStdString(), item}, value, "console");
            emit message(tr("Saved: %1 %2 = %3").arg(QString::fromStdString(condition), QString::fromStdString(item)).arg(value));
            Q_UNUSED(saved);
        } catch (const std::exception& e) {
            emit message(tr("Not saved: %1").arg(QString::fromUtf8(e.what())));
        }
        refresh();
    });
    connect(grid_, &AnswerGrid::entryChanged, this, [this](const QString& text) { entry_->setText(text.isEmpty() ? QString() : tr("Typed: %1 (Enter stores it)").arg(text)); });
    connect(grid_, &AnswerGrid::problem, this, &ExperimenterConsole::message);
    connect(start_, &QPushButton::clicked, this, [this] {
        if (!study_ || !headset_) return;
        if (headset_->isActive()) {
            headset_->stop();
            return;
        }
        session_participant_ = participant_->currentText();
        session_room_ = room_->currentData().toString();
        shown_index_ = 0;
        session_is_ours_ = headset_->startStudy(QString::fromStdString(study_->path()), session_participant_, session_room_, QLocale().name(),
                                                simulator_->isChecked(), QString());
        updateHeadsetState();
    });
    connect(panel_, &QPushButton::clicked, this, [this] {
        if (headset_) headset_->sendCommand({{"command", "questionnaire"}});  // toggles it
    });
    if (headset_) {
        connect(headset_, &HeadsetLauncher::stateChanged, this, &ExperimenterConsole::updateHeadsetState);
        connect(headset_, &HeadsetLauncher::sessionEvent, this, &ExperimenterConsole::headsetEvent);
    }
    timer_ = new QTimer(this);
    timer_->setInterval(1000);  // the headset's answers, within a second
    connect(timer_, &QTimer::timeout, this, &ExperimenterConsole::refresh);
    retranslate();
    setStudy(nullptr);
}

ExperimenterConsole::~ExperimenterConsole() = default;

void ExperimenterConsole::retranslate() {
    participant_label_->setText(tr("Participant"));
    room_label_->setText(tr("Room"));
    questionnaire_label_->setText(tr("Questionnaire"));
    next_unanswered_->setText(tr("Next unanswered"));
    simulator_->setText(tr("in the simulator"));
    panel_->setText(tr("Questionnaire in the headset"));
    panel_->setToolTip(tr("Open or close the questionnaire panel in the headset"));
    updateHeadsetState();
}

void ExperimenterConsole::setStudy(study::StudyDatabase* study) {
    study_ = study;
    const QSignalBlocker block_p(participant_), block_q(questionnaire_);
    participant_->clear();
    questionnaire_->clear();
    if (study_) {
        for (const auto& p : study_->plan().participants) participant_->addItem(QString::fromStdString(p.id));
        for (const auto& q : study_->questionnaires())
            questionnaire_->addItem(QString::fromStdString(q.title.in(QLocale().name().toStdString())), QString::fromStdString(q.id));
        timer_->start();
    } else {
        timer_->stop();
    }
    setEnabled(study_ != nullptr);
    rebuildRooms();
}

void ExperimenterConsole::selectParticipant(const QString& participant, const QString& room) {
    participant_->setCurrentIndex(participant_->findText(participant));
    room_->setCurrentIndex(room_->findData(room));
}

void ExperimenterConsole::selectQuestionnaire(const QString& id) { questionnaire_->setCurrentIndex(questionnaire_->findData(id)); }

void ExperimenterConsole::rebuildRooms() {
    const QSignalBlocker block(room_);
    room_->clear();
    if (study_)
        if (const auto* p = study_->plan().participant(participant_->currentText().toStdString()))
            for (std::size_t k = 0; k < p->visits.size(); ++k)
                room_->addItem(tr("%1 (room %2 of %3)").arg(QString::fromStdString(p->visits[k].room)).arg(k + 1).arg(p->visits.size()),
                               QString::fromStdString(p->visits[k].room));
    rebuildConditionButtons();
    refresh();
}

std::vector<std::string> ExperimenterConsole::conditions() const {
    if (!study_) return {};
    const auto* p = study_->plan().participant(participant_->currentText().toStdString());
    const auto* visit = p ? p->visit(room_->currentData().toString().toStdString()) : nullptr;
    return visit ? visit->conditions : std::vector<std::string>{};
}

void ExperimenterConsole::rebuildConditionButtons() {
    for (QPushButton* b : condition_buttons_) delete b;
    condition_buttons_.clear();
    const auto order = conditions();
    QStringList text;
    for (std::size_t c = 0; c < order.size(); ++c) {
        const QString letter(QChar('A' + static_cast<int>(c)));
        text << QStringLiteral("%1 = %2").arg(letter, QString::fromStdString(order[c]));
        auto* button = new QPushButton(tr("Show %1").arg(letter));
        button->setObjectName(QStringLiteral("console_show_%1").arg(letter));
        connect(button, &QPushButton::clicked, this, [this, c] {
            if (headset_) headset_->sendCommand({{"command", "show"}, {"index", static_cast<int>(c)}});
        });
        show_buttons_->addWidget(button);
        condition_buttons_.push_back(button);
    }
    order_->setText(order.empty() ? QString() : tr("Order: %1").arg(text.join(QStringLiteral("  ·  "))));
    updateHeadsetState();
}

QString ExperimenterConsole::headsetShows() const {
    if (!headset_ || !headset_->isActive() || !session_is_ours_) return {};
    std::vector<std::string> order;
    if (study_)
        if (const auto* p = study_->plan().participant(session_participant_.toStdString()))
            if (const auto* v = p->visit(session_room_.toStdString())) order = v->conditions;
    if (shown_index_ < 0 || shown_index_ >= static_cast<int>(order.size())) return {};
    return QStringLiteral("%1 (%2)").arg(QChar('A' + shown_index_)).arg(QString::fromStdString(order[static_cast<std::size_t>(shown_index_)]));
}

void ExperimenterConsole::updateHeadsetState() {
    const bool active = headset_ && headset_->isActive();
    start_->setText(active ? tr("End headset session") : tr("Start headset session"));
    start_->setEnabled(study_ != nullptr && headset_ != nullptr);
    headset_state_->setText(headset_ ? headset_->message() : tr("No headset"));
    const bool ours = active && session_is_ours_ && session_participant_ == participant_->currentText() && session_room_ == room_->currentData().toString();
    for (QPushButton* b : condition_buttons_) b->setEnabled(ours);
    panel_->setEnabled(ours);
    const QString shows = headsetShows();
    shows_->setText(shows.isEmpty() ? tr("The headset shows nothing of this study now")
                                    : tr("The headset shows %1 (%2 in %3)").arg(shows, session_participant_, session_room_));
    if (!active) session_is_ours_ = false;
}

void ExperimenterConsole::headsetEvent(const QJsonObject& event) {
    const QString kind = event.value("kind").toString();
    int index = -1;
    if (kind == "switch" || kind == "pose") index = event.value(kind == "switch" ? "index" : "reconstruction").toInt(-1);
    if (index >= 0 && index != shown_index_) {
        shown_index_ = index;
        updateHeadsetState();
    }
    if (kind == "answer") refresh();  // the participant answered on the panel
}

void ExperimenterConsole::refresh() {
    if (!study_) {
        grid_->display(nullptr, {}, {}, {});
        progress_->setValue(0);
        return;
    }
    const std::string participant = participant_->currentText().toStdString(), room = room_->currentData().toString().toStdString();
    std::vector<study::Answer> current;
    try {
        study_->refreshPlan();
        current = study_->currentAnswers(participant, room);
    } catch (const std::exception& e) {
        emit message(tr("The study cannot be read: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    const bool changed = current.size() != last_answers_.size() ||
                         !std::equal(current.begin(), current.end(), last_answers_.begin(), [](const auto& a, const auto& b) { return a.id == b.id; });
    const auto* questionnaire = study_->questionnaire(questionnaire_->currentData().toString().toStdString());
    const QString shown_for = QString::fromStdString(participant + "/" + room);
    // The timer's tick does nothing more while nothing changed: the history (for the tooltips)
    // is read only for a grid that is redrawn.
    if (!changed && questionnaire == shown_questionnaire_ && shown_for == shown_for_ && grid_->rowCount() > 0) return;
    try {
        grid_->display(questionnaire, conditions(), current, study_->allAnswers());
    } catch (const std::exception& e) {
        emit message(tr("The study cannot be read: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    shown_questionnaire_ = questionnaire;
    shown_for_ = shown_for;
    if (questionnaire) {
        // The scale at a glance: each anchor at its value, as the experimenter types it.
        QStringList anchors;
        for (const auto& [value, text] : questionnaire->anchors) {
            const double shown = value + questionnaire->scale.display_offset;
            anchors << QStringLiteral("%1%2 %3")
                           .arg(questionnaire->scale.display_offset != 0 && shown > 0 ? "+" : "")
                           .arg(shown)
                           .arg(QString::fromStdString(text.in(QLocale().name().toStdString())));
        }
        scale_->setText(tr("Scale %1 to %2: %3")
                            .arg(questionnaire->scale.min + questionnaire->scale.display_offset)
                            .arg(questionnaire->scale.max + questionnaire->scale.display_offset)
                            .arg(anchors.join(QStringLiteral("  ·  "))));
    }
    last_answers_ = current;
    const auto progress = study::progressOf(study_->plan(), study_->questionnaires(), current, participant, room);
    answered_ = progress.answered;
    expected_ = progress.expected;
    progress_->setMaximum(std::max(1, progress.expected));
    progress_->setValue(progress.answered);
    progress_->setFormat(tr("%1 of %2 answered in this room").arg(progress.answered).arg(progress.expected));
    // Each questionnaire's own count in the chooser.
    for (int k = 0; k < questionnaire_->count(); ++k) {
        const auto* q = study_->questionnaire(questionnaire_->itemData(k).toString().toStdString());
        if (!q) continue;
        const auto own = study::progressOf(study_->plan(), {*q}, current, participant, room);
        questionnaire_->setItemText(
            k, QStringLiteral("%1  (%2/%3)").arg(QString::fromStdString(q->title.in(QLocale().name().toStdString()))).arg(own.answered).arg(own.expected));
    }
}

}  // namespace mrc::studio
