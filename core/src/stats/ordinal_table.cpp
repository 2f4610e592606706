#include "mrc/stats/ordinal_table.h"

#include "mrc/util/error.h"
#include "mrc/util/text_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

namespace mrc::stats {

namespace {

bool missing(const std::string& cell) { return cell.empty() || cell == "NA"; }

bool asNumber(const std::string& text, double& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && std::isfinite(value);
}

// A factor's levels in R's order: numerically when all are numbers, else by text.
std::vector<std::string> sortedLevels(const std::set<std::string>& values) {
    std::vector<std::string> levels(values.begin(), values.end());
    double a = 0, b = 0;
    const bool numeric = std::all_of(levels.begin(), levels.end(), [&](const std::string& v) { return asNumber(v, a); });
    if (numeric)
        std::sort(levels.begin(), levels.end(), [&](const std::string& x, const std::string& y) {
            asNumber(x, a);
            asNumber(y, b);
            return a < b;
        });
    return levels;
}

int columnOf(const Table& t, const std::string& name) {
    const auto it = std::find(t.columns.begin(), t.columns.end(), name);
    if (it == t.columns.end()) {
        std::string known;
        for (const std::string& c : t.columns) known += (known.empty() ? "" : ", ") + c;
        throw ParameterError(t.source + ": no column '" + name + "' (the columns: " + known + ")");
    }
    return static_cast<int>(it - t.columns.begin());
}

}  // namespace

Table readCsvTable(const std::string& path) {
    const std::string text = readTextFile(path);
    Table table;
    table.source = path;
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false, cell_started = false;
    std::size_t line = 1;
    const auto endRow = [&] {
        row.push_back(cell);
        cell.clear();
        cell_started = false;
        if (row.size() == 1 && row[0].empty()) {  // a blank line
            row.clear();
            return;
        }
        if (table.columns.empty()) {
            table.columns = row;
        } else {
            if (row.size() != table.columns.size())
                throw ParameterError(path + " line " + std::to_string(line) + ": " + std::to_string(row.size()) + " cells, the header has " +
                                     std::to_string(table.columns.size()));
            table.rows.push_back(row);
        }
        row.clear();
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                if (c == '\n') ++line;
                cell += c;
            }
            continue;
        }
        if (c == '"' && !cell_started) {
            quoted = cell_started = true;
        } else if (c == ',') {
            row.push_back(cell);
            cell.clear();
            cell_started = false;
        } else if (c == '\n') {
            endRow();
            ++line;
        } else if (c != '\r') {
            cell += c;
            cell_started = true;
        }
    }
    if (quoted) throw ParameterError(path + " line " + std::to_string(line) + ": a quoted cell is not closed");
    if (!cell.empty() || !row.empty()) endRow();
    if (table.columns.empty()) throw ParameterError(path + ": no header line");
    return table;
}

std::vector<Term> OrdinalModel::terms() const {
    std::vector<Term> out;
    for (const Factor& f : factors) out.push_back({f.name, f.columns});
    return out;
}

OrdinalModel buildOrdinalModel(const Table& table, const std::string& response, const std::vector<std::string>& fixed,
                               const std::string& random, const std::map<std::string, std::vector<std::string>>& level_order) {
    OrdinalModel m;
    m.response = response;
    m.random = random;
    const int response_column = columnOf(table, response);
    std::vector<int> fixed_columns;
    for (const std::string& name : fixed) {
        if (name == response || name == random) throw ParameterError("'" + name + "' cannot be both the response and a term");
        fixed_columns.push_back(columnOf(table, name));
    }
    const int random_column = random.empty() ? -1 : columnOf(table, random);
    // Rows with every used cell present.
    std::vector<const std::vector<std::string>*> rows;
    for (const auto& row : table.rows) {
        bool complete = !missing(row[static_cast<std::size_t>(response_column)]);
        for (const int c : fixed_columns) complete = complete && !missing(row[static_cast<std::size_t>(c)]);
        if (random_column >= 0) complete = complete && !missing(row[static_cast<std::size_t>(random_column)]);
        if (complete) rows.push_back(&row);
        else ++m.rows_dropped;
    }
    if (rows.empty()) throw ParameterError(table.source + ": no row has every column the model uses");
    const auto levelsOf = [&](int column) {
        std::set<std::string> values;
        for (const auto* row : rows) values.insert((*row)[static_cast<std::size_t>(column)]);
        // A given order first (the levels present, in that order), then any others as R sorts them.
        const auto given = level_order.find(table.columns[static_cast<std::size_t>(column)]);
        if (given == level_order.end()) return sortedLevels(values);
        std::vector<std::string> ordered;
        for (const std::string& level : given->second)
            if (values.erase(level)) ordered.push_back(level);
        for (const std::string& level : sortedLevels(values)) ordered.push_back(level);
        return ordered;
    };
    m.data.levels = levelsOf(response_column);
    if (m.data.levels.size() < 2)
        throw ParameterError(table.source + ": the response '" + response + "' takes one value only (" + m.data.levels.front() + ")");
    std::map<std::string, int> response_index;
    for (std::size_t k = 0; k < m.data.levels.size(); ++k) response_index[m.data.levels[k]] = static_cast<int>(k);
    // Fixed factors: treatment contrasts.
    int next_column = 0;
    for (std::size_t f = 0; f < fixed.size(); ++f) {
        Factor factor;
        factor.name = fixed[f];
        factor.levels = levelsOf(fixed_columns[f]);
        if (factor.levels.size() < 2)
            throw ParameterError(table.source + ": the term '" + fixed[f] + "' takes one value only (" + factor.levels.front() +
                                 "): nothing to compare");
        for (std::size_t k = 1; k < factor.levels.size(); ++k) {
            factor.columns.push_back(next_column++);
            m.data.coefficients.push_back(factor.name + factor.levels[k]);
        }
        m.factors.push_back(factor);
    }
    m.data.design = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), next_column);
    std::map<std::string, int> group_index;
    if (random_column >= 0) {
        m.data.groups = levelsOf(random_column);
        for (std::size_t g = 0; g < m.data.groups.size(); ++g) group_index[m.data.groups[g]] = static_cast<int>(g);
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& row = *rows[i];
        m.data.response.push_back(response_index.at(row[static_cast<std::size_t>(response_column)]));
        for (std::size_t f = 0; f < m.factors.size(); ++f) {
            const Factor& factor = m.factors[f];
            const auto level = std::find(factor.levels.begin(), factor.levels.end(), row[static_cast<std::size_t>(fixed_columns[f])]);
            const auto k = static_cast<std::size_t>(level - factor.levels.begin());
            if (k > 0) m.data.design(static_cast<Eigen::Index>(i), factor.columns[k - 1]) = 1.0;
        }
        if (random_column >= 0) m.data.group.push_back(group_index.at(row[static_cast<std::size_t>(random_column)]));
    }
    m.formula = response + " ~ ";
    for (std::size_t f = 0; f < fixed.size(); ++f) m.formula += (f ? " + " : "") + fixed[f];
    if (fixed.empty()) m.formula += "1";
    if (!random.empty()) m.formula += " + (1|" + random + ")";
    return m;
}

std::vector<LevelPrediction> predictLevels(const OrdinalModel& model, const ClmmFit& fit, const std::string& term) {
    const auto factor = std::find_if(model.factors.begin(), model.factors.end(), [&](const Factor& f) { return f.name == term; });
    if (factor == model.factors.end()) throw ParameterError("no fixed term '" + term + "' to predict for");
    if (!fit.converged) throw ParameterError("the fit did not converge: no predictions (" + fit.message + ")");
    // The response levels' values.
    std::vector<double> values;
    double v = 0;
    for (std::size_t k = 0; k < model.data.levels.size(); ++k)
        values.push_back(asNumber(model.data.levels[k], v) ? v : static_cast<double>(k + 1));
    // The design row of each level: its own dummy, the other terms' dummies at 1 / their levels.
    const Eigen::Index p = fit.beta.size(), K = fit.thresholds.size();
    Eigen::VectorXd base = Eigen::VectorXd::Zero(p);
    for (const Factor& f : model.factors)
        if (f.name != term)
            for (const int c : f.columns) base[c] = 1.0 / static_cast<double>(f.levels.size());
    const auto predict = [&](const Eigen::VectorXd& theta, const Eigen::VectorXd& beta, const Eigen::VectorXd& x, std::vector<double>* probabilities) {
        const double eta = x.dot(beta);
        double expected = 0, below = 0;
        for (Eigen::Index k = 0; k <= K; ++k) {
            const double upto = k == K ? 1.0 : 1.0 / (1.0 + std::exp(-(theta[k] - eta)));
            const double pk = upto - below;
            below = upto;
            expected += pk * values[static_cast<std::size_t>(k)];
            if (probabilities) probabilities->push_back(pk);
        }
        return expected;
    };
    std::vector<LevelPrediction> out;
    for (std::size_t l = 0; l < factor->levels.size(); ++l) {
        Eigen::VectorXd x = base;
        if (l > 0) x[factor->columns[l - 1]] = 1.0;
        LevelPrediction prediction;
        prediction.level = factor->levels[l];
        prediction.expected = predict(fit.thresholds, fit.beta, x, &prediction.probabilities);
        // Delta method: the expected rating's gradient in (θ, β) by central differences.
        Eigen::VectorXd gradient(K + p);
        const double h = 1e-6;
        for (Eigen::Index i = 0; i < K + p; ++i) {
            Eigen::VectorXd t1 = fit.thresholds, t2 = fit.thresholds, b1 = fit.beta, b2 = fit.beta;
            if (i < K) t1[i] += h, t2[i] -= h;
            else b1[i - K] += h, b2[i - K] -= h;
            gradient[i] = (predict(t1, b1, x, nullptr) - predict(t2, b2, x, nullptr)) / (2 * h);
        }
        const Eigen::MatrixXd V = fit.covariance.topLeftCorner(K + p, K + p);
        prediction.expected_se = std::sqrt(gradient.dot(V * gradient));
        prediction.ci_low = prediction.expected - 1.959963984540054 * prediction.expected_se;
        prediction.ci_high = prediction.expected + 1.959963984540054 * prediction.expected_se;
        out.push_back(prediction);
    }
    return out;
}

}  // namespace mrc::stats
