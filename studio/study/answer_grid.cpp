#include "study/answer_grid.h"

#include <QHeaderView>
#include <QKeyEvent>

#include <cmath>

namespace mrc::studio {

namespace {

const QColor kUnanswered(255, 224, 178);  // amber: still to ask

QString shown(const study::Scale& scale, double value) {
    const double v = value + scale.display_offset;
    QString text = QString::number(v, 'g', 6);
    if (scale.display_offset != 0 && v > 0) text.prepend('+');
    return text;
}

// One keystroke is a whole answer where every value of the scale is one digit, shown as stored.
bool singleKey(const study::Scale& scale) { return scale.display_offset == 0 && scale.min >= 0 && scale.max <= 9 && scale.step == 1; }

}  // namespace

AnswerGrid::AnswerGrid(QWidget* parent) : QTableWidget(parent) {
    setObjectName("answer_grid");
    setEditTriggers(QAbstractItemView::NoEditTriggers);  // typing goes through keyPressEvent: nothing is stored half-typed
    setSelectionMode(QAbstractItemView::SingleSelection);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    verticalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
}

void AnswerGrid::display(const study::Questionnaire* questionnaire, const std::vector<std::string>& conditions,
                      const std::vector<study::Answer>& current, const std::vector<study::Answer>& all) {
    const bool same_shape = questionnaire == questionnaire_ && conditions == conditions_;
    const int row = currentRow(), column = currentColumn();
    questionnaire_ = questionnaire;
    conditions_ = conditions;
    values_.clear();
    if (!questionnaire) {
        clear();
        setRowCount(0);
        setColumnCount(0);
        return;
    }
    const bool per_room = questionnaire->rated == study::Rated::PerRoom;
    std::map<std::pair<std::string, std::string>, const study::Answer*> latest;
    for (const study::Answer& a : current)
        if (a.key.questionnaire == questionnaire->id) {
            values_[{a.key.condition, a.key.item}] = a.value;
            latest[{a.key.condition, a.key.item}] = &a;
        }
    std::map<std::int64_t, const study::Answer*> by_id;
    for (const study::Answer& a : all) by_id[a.id] = &a;
    setRowCount(static_cast<int>(questionnaire->items.size()));
    setColumnCount(per_room ? 1 : static_cast<int>(conditions.size()));
    QStringList columns;
    if (per_room) columns << tr("Answer");
    else
        for (std::size_t c = 0; c < conditions.size(); ++c)
            columns << QStringLiteral("%1  %2").arg(QChar('A' + static_cast<int>(c))).arg(QString::fromStdString(conditions[c]));
    setHorizontalHeaderLabels(columns);
    const QString language = QLocale().name();
    QStringList rows;
    for (const study::Item& item : questionnaire->items) rows << QString::fromStdString(item.text.in(language.toStdString()));
    setVerticalHeaderLabels(rows);
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < columnCount(); ++c) {
            const auto [condition, item] = keyAt(r, c);
            auto* cell = new QTableWidgetItem;
            cell->setTextAlignment(Qt::AlignCenter);
            auto value = values_.find({condition, item});
            if (value == values_.end()) {
                cell->setText(QStringLiteral("\u2014"));
                cell->setBackground(kUnanswered);
                cell->setToolTip(tr("Not answered yet"));
            } else {
                cell->setText(shown(questionnaire->scale, value->second));
                // Who entered it, when, and what it replaced.
                const study::Answer* a = latest[{condition, item}];
                QString tip = tr("%1, %2 (%3)").arg(shown(questionnaire->scale, a->value), QString::fromStdString(a->entered_at), QString::fromStdString(a->device));
                for (std::int64_t earlier = a->replaces; earlier && by_id.count(earlier); earlier = by_id[earlier]->replaces) {
                    const study::Answer* e = by_id[earlier];
                    tip += "\n" + tr("replaced %1, %2 (%3)").arg(shown(questionnaire->scale, e->value), QString::fromStdString(e->entered_at),
                                                               QString::fromStdString(e->device));
                }
                cell->setToolTip(tip);
            }
            setItem(r, c, cell);
        }
    if (same_shape && row >= 0 && column >= 0) setCurrentCell(row, column);
    else setCurrentCell(0, 0);
}

std::pair<std::string, std::string> AnswerGrid::keyAt(int row, int column) const {
    if (!questionnaire_ || row < 0 || row >= static_cast<int>(questionnaire_->items.size())) return {};
    const std::string& item = questionnaire_->items[static_cast<std::size_t>(row)].id;
    if (questionnaire_->rated == study::Rated::PerRoom) return {"", item};
    if (column < 0 || column >= static_cast<int>(conditions_.size())) return {};
    return {conditions_[static_cast<std::size_t>(column)], item};
}

void AnswerGrid::moveToFirstUnanswered() {
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < columnCount(); ++c)
            if (!values_.count(keyAt(r, c))) {
                setCurrentCell(r, c);
                return;
            }
}

void AnswerGrid::advance() {
    int r = currentRow(), c = currentColumn() + 1;
    if (c >= columnCount()) {
        c = 0;
        ++r;
    }
    if (r < rowCount()) setCurrentCell(r, c);
}

void AnswerGrid::commit() {
    if (!questionnaire_ || entry_.isEmpty()) return;
    bool ok = false;
    const double typed = entry_.toDouble(&ok);
    const QString text = entry_;
    entry_.clear();
    emit entryChanged(entry_);
    const double value = typed - questionnaire_->scale.display_offset;
    if (!ok || !questionnaire_->scale.contains(value)) {
        emit problem(tr("%1 is not on this scale (%2 to %3)")
                         .arg(text, shown(questionnaire_->scale, questionnaire_->scale.min), shown(questionnaire_->scale, questionnaire_->scale.max)));
        return;
    }
    const auto [condition, item] = keyAt(currentRow(), currentColumn());
    if (item.empty()) return;
    emit entered(condition, item, value);
    advance();
}

void AnswerGrid::keyPressEvent(QKeyEvent* event) {
    const QString text = event->text();
    if (questionnaire_ && text.size() == 1 && (text[0].isDigit() || text == "-" || text == "+" || text == ".")) {
        entry_ += text;
        emit entryChanged(entry_);
        if (singleKey(questionnaire_->scale) && text[0].isDigit()) commit();
        return;
    }
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
        commit();
        return;
    }
    if (event->key() == Qt::Key_Backspace && !entry_.isEmpty()) {
        entry_.chop(1);
        emit entryChanged(entry_);
        return;
    }
    if (event->key() == Qt::Key_Escape) {
        entry_.clear();
        emit entryChanged(entry_);
        return;
    }
    if (event->key() == Qt::Key_Delete) {
        emit problem(tr("Answers are never deleted: type the right value to change it (the earlier one is kept as history)"));
        return;
    }
    QTableWidget::keyPressEvent(event);  // arrows, Tab, Home, ...
}

}  // namespace mrc::studio
