// mrcompare study fit DATA.csv --response R --fixed A,B --random G [--nagq N] [--pairwise A]:
// the study's ordinal model on any tidy table, printed as R's summary(clmm) prints it, or as
// JSON with every number (docs/study-statistics.md).
#include "../command.h"
#include "mrc/stats/clmm.h"
#include "mrc/stats/inference.h"
#include "mrc/stats/ordinal_table.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace mrc::cli {
namespace {

using nlohmann::json;

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string pText(double p) { return p < 2.2e-16 ? "< 2.2e-16" : format("%.3g", p); }

std::string stars(double p) { return p < 0.001 ? "***" : p < 0.01 ? "**" : p < 0.05 ? "*" : p < 0.1 ? "." : ""; }

struct Pairwise {
    const stats::Factor* factor = nullptr;
    std::vector<stats::Contrast> contrasts;
    std::vector<std::string> letters;  // per level, in the factor's order
    std::vector<stats::LevelPrediction> predictions;
};

Pairwise pairwise(const stats::ClmmFit& fit, const stats::Factor& factor) {
    Pairwise out;
    out.factor = &factor;
    out.contrasts = stats::pairwiseContrasts(fit, factor.levels, factor.columns);
    // Letters over the levels sorted by estimate (as emmeans' cld), BH-adjusted p at 0.05.
    const std::size_t n = factor.levels.size();
    const auto effect = [&](std::size_t k) { return k == 0 ? 0.0 : fit.beta[factor.columns[k - 1]]; };
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return effect(a) < effect(b); });
    std::vector<std::vector<double>> adjusted(n, std::vector<double>(n, 1.0));
    std::size_t c = 0;
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b, ++c) adjusted[a][b] = adjusted[b][a] = out.contrasts[c].p_adjusted;
    std::vector<std::vector<double>> sorted(n, std::vector<double>(n, 1.0));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) sorted[i][j] = adjusted[order[i]][order[j]];
    const std::vector<std::string> letters = stats::compactLetters(n, sorted);
    out.letters.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.letters[order[i]] = letters[i];
    return out;
}

json fitJson(const stats::OrdinalModel& model, const stats::ClmmFit& fit, int nodes, const std::vector<stats::WaldTest>& wald,
             const std::vector<Pairwise>& pairs) {
    json thresholds = json::array(), coefficients = json::array(), tests = json::array(), contrasts = json::object();
    for (Eigen::Index k = 0; k < fit.thresholds.size(); ++k)
        thresholds.push_back({{"name", model.data.levels[static_cast<std::size_t>(k)] + "|" + model.data.levels[static_cast<std::size_t>(k) + 1]},
                              {"estimate", fit.thresholds[k]},
                              {"se", fit.threshold_se[k]}});
    for (Eigen::Index j = 0; j < fit.beta.size(); ++j) {
        const double z = fit.beta[j] / fit.beta_se[j];
        coefficients.push_back({{"name", model.data.coefficients[static_cast<std::size_t>(j)]},
                                {"estimate", fit.beta[j]},
                                {"se", fit.beta_se[j]},
                                {"z", z},
                                {"p", stats::twoSidedNormalP(z)}});
    }
    for (const auto& w : wald) tests.push_back({{"term", w.term}, {"df", w.df}, {"chi_square", w.chi_square}, {"p", w.p}});
    for (const Pairwise& p : pairs) {
        json list = json::array();
        for (const auto& c : p.contrasts)
            list.push_back({{"contrast", c.first + " - " + c.second},
                            {"estimate", c.estimate},
                            {"se", c.se},
                            {"z", c.z},
                            {"p", c.p},
                            {"p_adjusted_bh", c.p_adjusted},
                            {"odds_ratio", c.odds_ratio},
                            {"ci_95", {c.ci_low, c.ci_high}}});
        json letters = json::object(), predictions = json::array();
        for (std::size_t k = 0; k < p.factor->levels.size(); ++k) letters[p.factor->levels[k]] = p.letters[k];
        for (const auto& q : p.predictions)
            predictions.push_back({{"level", q.level},
                                   {"probabilities", q.probabilities},
                                   {"expected_rating", q.expected},
                                   {"se", q.expected_se},
                                   {"ci_95", {q.ci_low, q.ci_high}}});
        contrasts[p.factor->name] = {{"contrasts", list}, {"letters", letters}, {"predictions", predictions}};
    }
    return {{"formula", model.formula},
            {"method", model.random.empty() ? "clm" : nodes > 1 ? "adaptive Gauss-Hermite quadrature" : "Laplace"},
            {"quadrature_nodes", model.random.empty() ? 0 : nodes},
            {"observations", model.data.response.size()},
            {"rows_dropped", model.rows_dropped},
            {"response_levels", model.data.levels},
            {"thresholds", thresholds},
            {"coefficients", coefficients},
            {"random", model.random.empty() ? json(nullptr)
                                            : json{{"group", model.random}, {"groups", model.data.groups.size()}, {"sigma", fit.sigma},
                                                   {"variance", fit.sigma * fit.sigma},
                                                   {"log_sigma_se", std::isfinite(fit.log_sigma_se) ? json(fit.log_sigma_se) : json(nullptr)},
                                                   {"sigma_at_zero", fit.sigma_at_zero}}},
            {"log_likelihood", fit.log_likelihood},
            {"aic", fit.aic},
            {"converged", fit.converged},
            {"message", fit.message},
            {"iterations", fit.iterations},
            {"max_gradient", fit.gradient_norm},
            {"hessian_condition", fit.hessian_condition},
            {"wald_type2", tests},
            {"pairwise", contrasts}};
}

void printFit(std::ostream& out, const stats::OrdinalModel& model, const stats::ClmmFit& fit, int nodes,
              const std::vector<stats::WaldTest>& wald, const std::vector<Pairwise>& pairs) {
    char line[256];
    if (model.random.empty()) out << "Cumulative link model\n";
    else if (nodes > 1) out << "Cumulative link mixed model fitted with the adaptive Gauss-Hermite quadrature approximation with " << nodes << " quadrature points\n";
    else out << "Cumulative link mixed model fitted with the Laplace approximation\n";
    out << "\nformula: " << model.formula << "\n\n";
    std::snprintf(line, sizeof line, " link  threshold nobs logLik  AIC    niter max.grad cond.H\n logit flexible  %-4zu %-7.2f %-6.2f %-5d %-8.2e %.1e\n",
                  model.data.response.size(), fit.log_likelihood, fit.aic, fit.iterations, fit.gradient_norm, fit.hessian_condition);
    out << line;
    if (model.rows_dropped) out << "(" << model.rows_dropped << " rows with a missing value left out)\n";
    if (!fit.converged) {
        out << "\nNOT CONVERGED: " << fit.message << "\nNo estimates are printed; they would not mean anything.\n";
        return;
    }
    if (!model.random.empty()) {
        std::snprintf(line, sizeof line, "\nRandom effects:\n Groups %-8s Name        Variance Std.Dev.\n %-15s (Intercept) %-8.4f %.4f\nNumber of groups:  %s %zu\n",
                      "", model.random.c_str(), fit.sigma * fit.sigma, fit.sigma, model.random.c_str(), model.data.groups.size());
        out << line;
        if (fit.sigma_at_zero) out << "Note: " << fit.message << ".\n";
    }
    out << "\nCoefficients:\n";
    std::snprintf(line, sizeof line, "%-16s %10s %10s %8s %10s\n", "", "Estimate", "Std. Error", "z value", "Pr(>|z|)");
    out << line;
    for (Eigen::Index j = 0; j < fit.beta.size(); ++j) {
        const double z = fit.beta[j] / fit.beta_se[j], p = stats::twoSidedNormalP(z);
        std::snprintf(line, sizeof line, "%-16s %10.4f %10.4f %8.3f %10s %s\n", model.data.coefficients[static_cast<std::size_t>(j)].c_str(),
                      fit.beta[j], fit.beta_se[j], z, pText(p).c_str(), stars(p).c_str());
        out << line;
    }
    out << "\nThreshold coefficients:\n";
    std::snprintf(line, sizeof line, "%-16s %10s %10s %8s\n", "", "Estimate", "Std. Error", "z value");
    out << line;
    for (Eigen::Index k = 0; k < fit.thresholds.size(); ++k) {
        const std::string name = model.data.levels[static_cast<std::size_t>(k)] + "|" + model.data.levels[static_cast<std::size_t>(k) + 1];
        std::snprintf(line, sizeof line, "%-16s %10.4f %10.4f %8.3f\n", name.c_str(), fit.thresholds[k], fit.threshold_se[k],
                      fit.thresholds[k] / fit.threshold_se[k]);
        out << line;
    }
    if (!wald.empty()) {
        out << "\nType II Wald chi-square tests:\n";
        std::snprintf(line, sizeof line, "%-16s %3s %9s %11s\n", "", "Df", "Chisq", "Pr(>Chisq)");
        out << line;
        for (const auto& w : wald) {
            std::snprintf(line, sizeof line, "%-16s %3d %9.4f %11s %s\n", w.term.c_str(), w.df, w.chi_square, pText(w.p).c_str(), stars(w.p).c_str());
            out << line;
        }
    }
    for (const Pairwise& p : pairs) {
        out << "\nPairwise contrasts of " << p.factor->name << " (latent scale; p adjusted by Benjamini-Hochberg):\n";
        std::snprintf(line, sizeof line, "%-24s %9s %8s %8s %10s %10s %10s %19s\n", "contrast", "estimate", "SE", "z", "p", "p (BH)",
                      "odds ratio", "95 % CI");
        out << line;
        for (const auto& c : p.contrasts) {
            const std::string name = c.first + " - " + c.second;
            std::snprintf(line, sizeof line, "%-24s %9.4f %8.4f %8.3f %10s %10s %10.4g   [%7.3f, %7.3f]\n", name.c_str(), c.estimate, c.se,
                          c.z, pText(c.p).c_str(), pText(c.p_adjusted).c_str(), c.odds_ratio, c.ci_low, c.ci_high);
            out << line;
        }
        out << "Letters (levels sharing a letter do not differ at 0.05):";
        for (std::size_t k = 0; k < p.factor->levels.size(); ++k) out << "  " << p.factor->levels[k] << " " << p.letters[k];
        out << "\nPredicted response probabilities (at the average participant) and expected rating:\n";
        std::snprintf(line, sizeof line, "%-16s", "");
        out << line;
        for (const std::string& level : model.data.levels) {
            std::snprintf(line, sizeof line, " %7s", level.c_str());
            out << line;
        }
        out << "   expected [95 % CI]\n";
        for (const auto& q : p.predictions) {
            std::snprintf(line, sizeof line, "%-16s", q.level.c_str());
            out << line;
            for (const double pk : q.probabilities) {
                std::snprintf(line, sizeof line, " %7.3f", pk);
                out << line;
            }
            std::snprintf(line, sizeof line, "   %.3f [%.3f, %.3f]\n", q.expected, q.ci_low, q.ci_high);
            out << line;
        }
    }
    out << "---\nSignif. codes:  0 '***' 0.001 '**' 0.01 '*' 0.05 '.' 0.1 ' ' 1\n";
}

}  // namespace

void addStudyFitCommand(CLI::App& study, Context& context) {
    auto* command = study.add_subcommand("fit", "The study's ordinal model (R ordinal's clm / clmm) on a tidy CSV table");
    struct Arguments {
        std::string file, response, random;
        std::vector<std::string> fixed, pairwise;
        int nagq = 1;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("data", a->file, "A tidy CSV table, one rating per row, with a header line")->required();
    command->add_option("--response", a->response, "The ordinal response column (its values sorted as R sorts a factor's)")->required();
    command->add_option("--fixed", a->fixed, "Fixed terms, each a factor column (its first level the reference)")->delimiter(',');
    command->add_option("--random", a->random, "A random intercept per value of this column (a participant); none: a clm");
    command->add_option("--nagq", a->nagq, "Quadrature nodes: 1 = the Laplace approximation (ordinal's default), more = adaptive Gauss-Hermite")
        ->capture_default_str();
    command->add_option("--pairwise", a->pairwise, "Pairwise contrasts (with letters) of these fixed terms' levels")->delimiter(',');
    command->callback([&context, a] {
        context.action = [&context, a] {
            if (a->nagq < 1 || a->nagq > 50) throw ParameterError("--nagq takes 1 (Laplace) to 50 nodes, not " + std::to_string(a->nagq));
            if (a->nagq > 1 && a->random.empty()) throw ParameterError("--nagq needs --random: quadrature integrates a random effect");
            for (const std::string& term : a->pairwise)
                if (std::find(a->fixed.begin(), a->fixed.end(), term) == a->fixed.end())
                    throw ParameterError("--pairwise " + term + ": not one of the --fixed terms");
            const stats::Table table = stats::readCsvTable(a->file);
            const stats::OrdinalModel model = stats::buildOrdinalModel(table, a->response, a->fixed, a->random);
            stats::ClmmParams params;
            params.quadrature_nodes = a->nagq;
            stats::ClmmFit fit;
            try {
                fit = model.random.empty() ? stats::fitClm(model.data, params) : stats::fitClmm(model.data, params);
            } catch (const ParameterError& e) {
                throw ParameterError(a->file + ": " + model.formula + ": " + e.what());
            }
            std::vector<stats::WaldTest> wald;
            std::vector<Pairwise> pairs;
            if (fit.converged) {
                wald = stats::waldTests(fit, model.terms());
                for (const std::string& term : a->pairwise)
                    for (const stats::Factor& f : model.factors)
                        if (f.name == term) {
                            pairs.push_back(pairwise(fit, f));
                            pairs.back().predictions = stats::predictLevels(model, fit, term);
                        }
            }
            if (context.json) context.out << fitJson(model, fit, a->nagq, wald, pairs).dump(2) << "\n";
            else printFit(context.out, model, fit, a->nagq, wald, pairs);
            return fit.converged ? 0 : 1;
        };
    });
}

}  // namespace mrc::cli
