// Tidy CSV of a study for R (read.csv) and pandas (read_csv): one row per answer, one per
// questionnaire score, the answers' history, and the headset sessions' logs joined by
// participant and room (their events, and how long each condition was shown). docs/study.md
// lists the columns.
#pragma once

#include "mrc/study/database.h"

#include <string>
#include <vector>

namespace mrc::study {

// Writes answers.csv, answer_history.csv, scores.csv, sessions.csv, session_events.csv and
// viewing_time.csv into `folder` (made if missing), each atomically; returns their paths.
std::vector<std::string> exportCsv(StudyDatabase& study, const std::string& folder);

// One CSV field, quoted when it must be (RFC 4180).
std::string csvField(const std::string& text);

}  // namespace mrc::study
