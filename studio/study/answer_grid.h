// The console's grid of one questionnaire: items down, the reconstructions across (in the
// participant's order, A, B, ...) or one column for an item rated once per room. Filled from the
// keyboard: type the value (as the scale shows it: -3..+3 on a bidirectional item) and Enter, or a
// single digit where the scale has only one-digit values; the cursor then moves on as the paper's
// procedure goes, across the reconstructions, then to the next item. Unanswered cells are marked.
#pragma once

#include "mrc/study/database.h"

#include <QTableWidget>

#include <functional>
#include <map>
#include <tuple>

namespace mrc::studio {

class AnswerGrid : public QTableWidget {
    Q_OBJECT
public:
    explicit AnswerGrid(QWidget* parent = nullptr);

    // What the grid shows: a questionnaire, the room's conditions in order, the current answers
    // and their history (answer id -> earlier values, oldest first) for the tooltips.
    void display(const study::Questionnaire* questionnaire, const std::vector<std::string>& conditions,
              const std::vector<study::Answer>& current, const std::vector<study::Answer>& all);
    // The (condition, item) of a cell; condition "" for a per-room item.
    std::pair<std::string, std::string> keyAt(int row, int column) const;
    void moveToFirstUnanswered();
    QString pendingEntry() const { return entry_; }

signals:
    // The experimenter entered a value (stored value, on the questionnaire's scale) for a cell.
    void entered(const std::string& condition, const std::string& item, double value);
    void entryChanged(const QString& text);  // what is typed so far, for the status line
    void problem(const QString& text);

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    void commit();
    void advance();
    const study::Questionnaire* questionnaire_ = nullptr;
    std::vector<std::string> conditions_;
    std::map<std::pair<std::string, std::string>, double> values_;  // (condition, item) -> value
    QString entry_;
};

}  // namespace mrc::studio
