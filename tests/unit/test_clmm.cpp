// The cumulative link models against R's ordinal on its own `wine` data (reference values in
// ../shared/data/study/reference.json, computed by R 4.2.2 with ordinal 2022.11-16).
#include "mrc/stats/clmm.h"
#include "mrc/stats/inference.h"
#include "mrc/stats/ordinal_table.h"
#include "mrc/stats/simulate.h"
#include "mrc/util/error.h"
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

using namespace mrc;

namespace {

// rating ~ temp + contact (+ (1|judge)), reference levels cold and no, as R's factors.
stats::OrdinalData wine() {
    return stats::buildOrdinalModel(stats::readCsvTable(test::sharedData("study/wine.csv")), "rating", {"temp", "contact"}, "judge").data;
}

nlohmann::json reference() {
    std::ifstream in(test::sharedData("study/reference.json"));
    return nlohmann::json::parse(in);
}

void expectFit(const stats::ClmmFit& fit, const nlohmann::json& r, double tolerance, double se_tolerance, bool random) {
    ASSERT_TRUE(fit.converged) << fit.message;
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(fit.thresholds[k], r["thresholds"][k].get<double>(), tolerance) << "threshold " << k;
        EXPECT_NEAR(fit.threshold_se[k], r["threshold_se"][k].get<double>(), se_tolerance) << "threshold SE " << k;
    }
    EXPECT_NEAR(fit.beta[0], r["beta_tempwarm"].get<double>(), tolerance);
    EXPECT_NEAR(fit.beta[1], r["beta_contactyes"].get<double>(), tolerance);
    EXPECT_NEAR(fit.beta_se[0], r["se_tempwarm"].get<double>(), se_tolerance);
    EXPECT_NEAR(fit.beta_se[1], r["se_contactyes"].get<double>(), se_tolerance);
    if (random) {
        EXPECT_NEAR(fit.sigma, r["sigma_judge"].get<double>(), tolerance);
    }
    EXPECT_NEAR(fit.log_likelihood, r["logLik"].get<double>(), tolerance);
    EXPECT_NEAR(fit.aic, r["AIC"].get<double>(), 2 * tolerance);
}

}  // namespace

TEST(Clmm, TheFixedEffectsFitMatchesRsClm) {
    MRC_REQUIRE_SHARED_DATA("study/wine.csv");
    const stats::ClmmFit fit = stats::fitClm(wine());
    std::printf("clm: beta %.9f %.9f logLik %.9f, %d iterations, gradient %.1e\n", fit.beta[0], fit.beta[1], fit.log_likelihood,
                fit.iterations, fit.gradient_norm);
    expectFit(fit, reference()["clm"], 1e-5, 1e-4, false);
}

TEST(Clmm, TheLaplaceFitMatchesRsClmm) {
    MRC_REQUIRE_SHARED_DATA("study/wine.csv");
    const stats::ClmmFit fit = stats::fitClmm(wine());
    std::printf("clmm Laplace: beta %.9f %.9f sigma %.9f logLik %.9f, %d iterations, gradient %.1e, condition %.0f\n", fit.beta[0],
                fit.beta[1], fit.sigma, fit.log_likelihood, fit.iterations, fit.gradient_norm, fit.hessian_condition);
    // To ordinal's printed fit within 1e-4 (its inner loop stops at a gradient of 1e-4), and to the
    // tightly converged reference closer still.
    expectFit(fit, reference()["clmm_laplace"], 1e-4, 1e-3, true);
    expectFit(fit, reference()["clmm_laplace_converged"], 1e-6, 1e-5, true);
}

TEST(Clmm, TheQuadratureFitMatchesRsClmmWithTenNodes) {
    MRC_REQUIRE_SHARED_DATA("study/wine.csv");
    stats::ClmmParams params;
    params.quadrature_nodes = 10;
    const stats::ClmmFit fit = stats::fitClmm(wine(), params);
    std::printf("clmm AGQ10: beta %.9f %.9f sigma %.9f logLik %.9f\n", fit.beta[0], fit.beta[1], fit.sigma, fit.log_likelihood);
    expectFit(fit, reference()["clmm_agq10"], 1e-4, 1e-3, true);
    expectFit(fit, reference()["clmm_agq10_converged"], 1e-6, 1e-5, true);
}

TEST(Clmm, GaussHermiteIntegratesPolynomialsExactly) {
    std::vector<double> x, w;
    stats::gaussHermite(10, x, w);
    double zeroth = 0, second = 0, eighteenth = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        zeroth += w[k];
        second += w[k] * x[k] * x[k];
        eighteenth += w[k] * std::pow(x[k], 18);
    }
    EXPECT_NEAR(zeroth, std::sqrt(M_PI), 1e-12);
    EXPECT_NEAR(second, std::sqrt(M_PI) / 2, 1e-12);
    // ∫ x^18 e^{−x²} = Γ(9.5): exact for 10 nodes (degree ≤ 19).
    EXPECT_NEAR(eighteenth / std::tgamma(9.5), 1.0, 1e-9);
    EXPECT_THROW(stats::gaussHermite(0, x, w), ParameterError);
}

TEST(Clmm, BadDataIsRefusedWithAClearMessage) {
    stats::OrdinalData d;
    EXPECT_THROW(stats::fitClm(d), ParameterError);  // no levels
    d.levels = {"low", "high"};
    d.response = {0, 1, 2};
    d.design = Eigen::MatrixXd::Zero(3, 0);
    EXPECT_THROW(stats::fitClm(d), ParameterError);  // a response outside its levels
    d.response = {0, 1, 1};
    EXPECT_THROW(stats::fitClmm(d), ParameterError);  // no groups
    d.design = Eigen::MatrixXd::Constant(3, 1, std::nan(""));
    EXPECT_THROW(stats::fitClm(d), ParameterError);  // NaN in the design
    // A coefficient the data cannot identify (it separates the levels perfectly): said, not printed.
    d.design = Eigen::MatrixXd(4, 1);
    d.design << 0, 0, 1, 1;
    d.response = {0, 0, 1, 1};
    d.coefficients = {"x"};
    const stats::ClmmFit separated = stats::fitClm(d);
    std::printf("separated: beta %.3g, condition %.3g, gradient %.2g: %s\n", separated.beta[0], separated.hessian_condition,
                separated.gradient_norm, separated.message.c_str());
    EXPECT_FALSE(separated.converged);
    EXPECT_FALSE(separated.message.empty());
    // A singular design: confounded columns (b repeats a; c is 1 everywhere, which the thresholds
    // carry) have no unique estimate, and the first such column is named.
    d.design = Eigen::MatrixXd(4, 2);
    d.design << 0, 0, 1, 1, 0, 0, 1, 1;
    d.design.col(1) = d.design.col(0);
    d.response = {0, 1, 0, 1};
    d.coefficients = {"a", "b"};
    try {
        stats::fitClm(d);
        ADD_FAILURE() << "a singular design was fitted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("the design is singular: the coefficient b is a combination"), std::string::npos) << e.what();
    }
    d.design.col(0).setOnes();
    d.coefficients = {"c", "b"};
    try {
        stats::fitClm(d);
        ADD_FAILURE() << "a design confounded with the thresholds was fitted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("the coefficient c is"), std::string::npos) << e.what();
    }
}

// The tests around the fit, against R: car-style Wald χ² (z² for one-df terms), emmeans' latent
// pairwise contrasts, p.adjust(method = "BH"), multcompView's letters, cor.test's exact Spearman.
TEST(StudyInference, WaldTestsAndContrastsOnTheWineFit) {
    MRC_REQUIRE_SHARED_DATA("study/wine.csv");
    const stats::ClmmFit fit = stats::fitClmm(wine());
    const auto wald = stats::waldTests(fit, {{"temp", {0}}, {"contact", {1}}});
    ASSERT_EQ(wald.size(), 2u);
    EXPECT_NEAR(wald[0].chi_square, 26.467, 0.01);  // (3.0630 / 0.59539)²
    EXPECT_NEAR(wald[1].chi_square, 12.817, 0.01);
    EXPECT_EQ(wald[0].df, 1);
    EXPECT_NEAR(wald[0].p, stats::twoSidedNormalP(std::sqrt(wald[0].chi_square)), 1e-12);  // one df: χ² = z²
    const auto contrasts = stats::pairwiseContrasts(fit, {"cold", "warm"}, {0});
    ASSERT_EQ(contrasts.size(), 1u);
    EXPECT_EQ(contrasts[0].first, "cold");
    EXPECT_NEAR(contrasts[0].estimate, -fit.beta[0], 1e-12);
    EXPECT_NEAR(contrasts[0].se, fit.beta_se[0], 1e-9);
    EXPECT_NEAR(contrasts[0].odds_ratio, std::exp(-fit.beta[0]), 1e-12);
    EXPECT_NEAR(contrasts[0].ci_high - contrasts[0].ci_low, 2 * 1.959964 * fit.beta_se[0], 1e-5);
    EXPECT_THROW(stats::pairwiseContrasts(fit, {"cold", "warm", "hot"}, {0}), ParameterError);
}

TEST(StudyInference, DistributionTailsBhLettersAndSpearman) {
    EXPECT_NEAR(stats::chiSquareUpperTail(3.841459, 1), 0.05, 1e-6);
    EXPECT_NEAR(stats::chiSquareUpperTail(5.991465, 2), 0.05, 1e-6);
    EXPECT_NEAR(stats::chiSquareUpperTail(18.307038, 10), 0.05, 1e-6);
    EXPECT_NEAR(stats::twoSidedStudentP(2.228139, 10), 0.05, 1e-6);
    EXPECT_NEAR(stats::twoSidedNormalP(1.959964), 0.05, 1e-6);
    // p.adjust(c(0.01, 0.04, 0.03, 0.005), "BH") = 0.02 0.04 0.04 0.02
    const auto bh = stats::benjaminiHochberg({0.01, 0.04, 0.03, 0.005});
    EXPECT_NEAR(bh[0], 0.02, 1e-12);
    EXPECT_NEAR(bh[1], 0.04, 1e-12);
    EXPECT_NEAR(bh[2], 0.04, 1e-12);
    EXPECT_NEAR(bh[3], 0.02, 1e-12);
    // Three levels, only the outer two differ: a, ab, b. None differ: a, a, a.
    std::vector<std::vector<double>> p(3, std::vector<double>(3, 1.0));
    p[0][2] = 0.01;
    EXPECT_EQ(stats::compactLetters(3, p), (std::vector<std::string>{"a", "ab", "b"}));
    EXPECT_EQ(stats::compactLetters(3, std::vector<std::vector<double>>(3, std::vector<double>(3, 1.0))),
              (std::vector<std::string>{"a", "a", "a"}));
    // Four levels, 1 and 2 apart from 3 and 4: a, a, b, b.
    std::vector<std::vector<double>> q(4, std::vector<double>(4, 1.0));
    q[0][2] = q[0][3] = q[1][2] = q[1][3] = 0.001;
    EXPECT_EQ(stats::compactLetters(4, q), (std::vector<std::string>{"a", "a", "b", "b"}));
    // cor.test(1:7, c(2, 1, 4, 3, 7, 5, 6), method = "spearman"): rho 0.8214286, S 10, p 0.03412698
    const auto s = stats::spearman({1, 2, 3, 4, 5, 6, 7}, {2, 1, 4, 3, 7, 5, 6});
    EXPECT_NEAR(s.rho, 0.8214285714, 1e-9);
    EXPECT_NEAR(s.s, 10, 1e-12);
    EXPECT_TRUE(s.exact);
    EXPECT_NEAR(s.p, 0.03412698413, 1e-10);
    // Exact at n = 12 too (beyond R's AS 89): a reversed order is the one permutation with the
    // largest S, so p = 2 / 12!.
    std::vector<double> up(12), down(12);
    for (int i = 0; i < 12; ++i) up[i] = i, down[i] = 11 - i;
    const auto reversed = stats::spearman(up, down);
    EXPECT_TRUE(reversed.exact);
    EXPECT_NEAR(reversed.rho, -1.0, 1e-12);
    EXPECT_NEAR(reversed.p / (2.0 / 479001600.0), 1.0, 1e-9);
    // Ties: ranks averaged, the t approximation, and said so.
    const auto tied = stats::spearman({1, 2, 2, 3, 4}, {1, 3, 2, 4, 5});
    EXPECT_FALSE(tied.exact);
    EXPECT_GT(tied.rho, 0.8);
    EXPECT_THROW(stats::spearman({1, 2}, {1, 2}), ParameterError);
    EXPECT_THROW(stats::spearman({1, 1, 1}, {1, 2, 3}), ParameterError);
}

namespace {

void writeCsv(const stats::Table& t, const std::string& path) {
    std::ofstream out(path);
    for (std::size_t c = 0; c < t.columns.size(); ++c) out << (c ? "," : "") << t.columns[c];
    out << "\n";
    for (const auto& row : t.rows) {
        for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << row[c];
        out << "\n";
    }
}

// R's clmm on the same CSV: every coefficient with its SE, σ, logLik, the condition term's Wald
// χ², and the BH-adjusted p of every pair of conditions, one "name value..." line each.
std::map<std::string, std::vector<double>> fitInR(const std::string& csv, const std::string& dir) {
    const std::string printed = test::runRscript(dir, "suppressMessages(library(ordinal))\n"
                             "d <- read.csv('" + csv + "', colClasses = 'character')\n"
                             "d$rating <- factor(as.integer(d$rating), ordered = TRUE)\n"
                             "d$condition <- factor(d$condition)\n"
                             "d$participant <- factor(d$participant)\n"
                             "m <- clmm(rating ~ condition + (1|participant), data = d)\n"
                             "V <- vcov(m); cf <- coef(m); se <- sqrt(diag(V))\n"
                             "for (n in names(cf)) cat('coef', n, format(cf[[n]], digits = 15), format(se[[n]], digits = 15), '\\n')\n"
                             "cat('sigma', format(as.numeric(attr(VarCorr(m)$participant, 'stddev')), digits = 15), '\\n')\n"
                             "cat('loglik', format(as.numeric(logLik(m)), digits = 15), '\\n')\n"
                             "b <- grep('^condition', names(cf))\n"
                             "cat('wald', format(as.numeric(t(cf[b]) %*% solve(V[b, b]) %*% cf[b]), digits = 15), '\\n')\n"
                             "lv <- levels(d$condition); beta <- c(0, cf[b]); Vb <- matrix(0, length(lv), length(lv)); Vb[-1, -1] <- V[b, b]\n"
                             "p <- c(); for (i in 1:(length(lv) - 1)) for (j in (i + 1):length(lv)) {\n"
                             "  L <- rep(0, length(lv)); L[i] <- 1; L[j] <- -1\n"
                             "  p <- c(p, 2 * pnorm(-abs(sum(L * beta) / sqrt(drop(t(L) %*% Vb %*% L))))) }\n"
                             "cat('bh', format(p.adjust(p, 'BH'), digits = 15), '\\n')\n");
    std::map<std::string, std::vector<double>> values;
    std::istringstream in(printed);
    for (std::string line; std::getline(in, line);) {
        std::stringstream words(line);
        std::string kind, name;
        words >> kind;
        if (kind == "coef") words >> name;
        else name = kind;
        for (double v; words >> v;) values[name].push_back(v);
    }
    return values;
}

}  // namespace

// Studies neither side made (our simulator: 5 conditions, 20-30 participants, a 7-point item),
// fitted by us and by R's clmm (Laplace): every estimate, SE, σ, logLik, the Wald χ² and the BH p.
TEST(StudyStatistics, FitsOfSimulatedStudiesMatchRsClmm) {
    MRC_REQUIRE_R_ORDINAL();
    for (const std::uint64_t seed : {1, 2, 3}) {
        stats::SimulatedStudyParams p;
        p.seed = seed;
        p.participants = 15 + 5 * static_cast<int>(seed);  // 20, 25, 30
        const stats::Table table = stats::simulateRatingStudy(p);
        std::string name = "clmm_vs_r_";
        name += std::to_string(seed);
        const std::string dir = test::tempDir(name);
        writeCsv(table, dir + "/study.csv");
        const auto r = fitInR(dir + "/study.csv", dir);
        const stats::OrdinalModel model = stats::buildOrdinalModel(table, "rating", {"condition"}, "participant");
        const auto t0 = std::chrono::steady_clock::now();
        const stats::ClmmFit fit = stats::fitClmm(model.data);
        std::printf("  our fit: %d iterations, %.2f s\n", fit.iterations, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        ASSERT_TRUE(fit.converged) << fit.message << " (" << fit.iterations << " iterations, gradient " << fit.gradient_norm << ")";
        // ordinal stops its inner loop at a gradient of 1e-4 and its outer one near 1e-6: its last
        // digits carry that, so estimates agree to 1e-3 and SEs to 1e-3 relative.
        for (Eigen::Index k = 0; k < fit.thresholds.size(); ++k) {
            const std::string name = model.data.levels[static_cast<std::size_t>(k)] + "|" + model.data.levels[static_cast<std::size_t>(k) + 1];
            ASSERT_EQ(r.count(name), 1u) << name;
            EXPECT_NEAR(fit.thresholds[k], r.at(name)[0], 1e-3) << "seed " << seed << " " << name;
            EXPECT_NEAR(fit.threshold_se[k] / r.at(name)[1], 1.0, 1e-3) << "seed " << seed << " " << name;
        }
        for (Eigen::Index j = 0; j < fit.beta.size(); ++j) {
            const std::string& name = model.data.coefficients[static_cast<std::size_t>(j)];
            ASSERT_EQ(r.count(name), 1u) << name;
            EXPECT_NEAR(fit.beta[j], r.at(name)[0], 1e-3) << "seed " << seed << " " << name;
            EXPECT_NEAR(fit.beta_se[j] / r.at(name)[1], 1.0, 1e-3) << "seed " << seed << " " << name;
        }
        // R evaluates its logLik with the modes solved to a gradient of 1e-4: at R's own estimates
        // our likelihood is up to 1.3e-3 above the logLik R prints (seed 1), and σ, in the flat
        // direction, moves by 0.1 % for 1e-5 of likelihood. So: the same optimum (our likelihood
        // at R's estimates within 1e-4 of ours), never below R's, σ to 0.2 %.
        EXPECT_NEAR(fit.sigma / r.at("sigma")[0], 1.0, 2e-3) << "seed " << seed;
        EXPECT_GE(fit.log_likelihood, r.at("loglik")[0] - 1e-6) << "seed " << seed;
        EXPECT_NEAR(fit.log_likelihood, r.at("loglik")[0], 2e-3) << "seed " << seed;
        const auto wald = stats::waldTests(fit, model.terms());
        EXPECT_NEAR(wald[0].chi_square / r.at("wald")[0], 1.0, 2e-3) << "seed " << seed;
        const auto contrasts = stats::pairwiseContrasts(fit, model.factors[0].levels, model.factors[0].columns);
        ASSERT_EQ(contrasts.size(), r.at("bh").size());
        for (std::size_t c = 0; c < contrasts.size(); ++c)
            EXPECT_NEAR(contrasts[c].p_adjusted / r.at("bh")[c], 1.0, 5e-3) << "seed " << seed << " pair " << c;
        {
            Eigen::VectorXd theta(fit.thresholds.size()), beta(fit.beta.size());
            for (Eigen::Index k = 0; k < theta.size(); ++k)
                theta[k] = r.at(model.data.levels[static_cast<std::size_t>(k)] + "|" + model.data.levels[static_cast<std::size_t>(k) + 1])[0];
            for (Eigen::Index j = 0; j < beta.size(); ++j) beta[j] = r.at(model.data.coefficients[static_cast<std::size_t>(j)])[0];
            EXPECT_NEAR(stats::negativeLogLikelihood(model.data, theta, beta, r.at("sigma")[0]), -fit.log_likelihood, 1e-4) << "seed " << seed;
        }
        std::printf("seed %llu: %zu ratings, beta c5 %.6f (R %.6f), sigma %.6f (R %.6f), logLik %.6f (R %.6f), Wald %.4f (R %.4f)\n",
                    static_cast<unsigned long long>(seed), model.data.response.size(), fit.beta[3], r.at("conditionc5")[0], fit.sigma,
                    r.at("sigma")[0], fit.log_likelihood, r.at("loglik")[0], wald[0].chi_square, r.at("wald")[0]);
    }
}

// Participants who are no more alike than strangers: σ's optimum is its boundary 0, where log σ
// has no finite optimum. The fit is then the fixed-effects one, said so; R's clmm lands on the
// same likelihood (with σ near 1e-5 and, often, NaN SEs).
TEST(Clmm, ABoundaryFitAtSigmaZeroIsTheFixedEffectsFit) {
    const bool have_r = test::haveROrdinal();
    int boundaries = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        stats::SimulatedStudyParams p;
        p.seed = seed;
        p.participants = 12;
        p.participant_sigma = 0.0;
        const stats::Table table = stats::simulateRatingStudy(p);
        const stats::OrdinalModel model = stats::buildOrdinalModel(table, "rating", {"condition"}, "participant");
        const stats::ClmmFit mixed = stats::fitClmm(model.data);
        ASSERT_TRUE(mixed.converged) << "seed " << seed << ": " << mixed.message;
        if (!mixed.sigma_at_zero) continue;
        ++boundaries;
        const stats::ClmmFit fixed = stats::fitClm(model.data);
        EXPECT_EQ(mixed.sigma, 0.0);
        EXPECT_NEAR(mixed.log_likelihood, fixed.log_likelihood, 1e-12);
        EXPECT_NEAR(mixed.aic, fixed.aic + 2, 1e-9);
        EXPECT_NE(mixed.message.find("boundary"), std::string::npos);
        for (Eigen::Index j = 0; j < mixed.beta.size(); ++j) EXPECT_NEAR(mixed.beta[j], fixed.beta[j], 1e-12);
        // The random intercept adds nothing: the likelihood at a small σ is no higher.
        EXPECT_GE(-stats::negativeLogLikelihood(model.data, fixed.thresholds, fixed.beta, 0.0),
                  -stats::negativeLogLikelihood(model.data, fixed.thresholds, fixed.beta, 0.1) - 1e-9);
        if (have_r && boundaries == 1) {
            std::string name = "clmm_boundary_";
            name += std::to_string(seed);
            const std::string dir = test::tempDir(name);
            writeCsv(table, dir + "/study.csv");
            // R cannot give the covariance here (its Hessian is not positive definite): estimates only.
            std::istringstream in(test::runRscript(dir, "suppressMessages(library(ordinal))\n"
                                             "d <- read.csv('" + dir + "/study.csv', colClasses = 'character')\n"
                                             "d$rating <- factor(as.integer(d$rating), ordered = TRUE)\n"
                                             "d$condition <- factor(d$condition); d$participant <- factor(d$participant)\n"
                                             "m <- suppressWarnings(clmm(rating ~ condition + (1|participant), data = d))\n"
                                             "cat(format(as.numeric(attr(VarCorr(m)$participant, 'stddev')), digits = 15),\n"
                                             "    format(as.numeric(logLik(m)), digits = 15), format(coef(m)[grep('^condition', names(coef(m)))], digits = 15), '\\n')\n"));
            double sigma = 1, loglik = 0;
            in >> sigma >> loglik;
            EXPECT_LT(sigma, 0.01) << "seed " << seed;
            EXPECT_NEAR(loglik, mixed.log_likelihood, 1e-3) << "seed " << seed;
            for (Eigen::Index j = 0; j < mixed.beta.size(); ++j) {
                double beta = 0;
                in >> beta;
                EXPECT_NEAR(beta, mixed.beta[j], 1e-2) << "seed " << seed << " " << model.data.coefficients[static_cast<std::size_t>(j)];
            }
            std::printf("boundary fit, seed %llu: logLik %.6f (R %.6f, its sigma %.1e)\n", static_cast<unsigned long long>(seed), mixed.log_likelihood, loglik, sigma);
        }
    }
    EXPECT_GE(boundaries, 1) << "no seed put σ at its boundary: the check did not run";
}

// Predicted probabilities and expected ratings per level (emmeans' "prob" and "mean.class"): at
// b = 0, the other term averaged over its levels; checked against the model's formula by hand.
TEST(StudyInference, PredictedRatingsPerLevel) {
    MRC_REQUIRE_SHARED_DATA("study/wine.csv");
    const stats::OrdinalModel model = stats::buildOrdinalModel(stats::readCsvTable(test::sharedData("study/wine.csv")), "rating",
                                                               {"temp", "contact"}, "judge");
    const stats::ClmmFit fit = stats::fitClmm(model.data);
    const auto predictions = stats::predictLevels(model, fit, "temp");
    ASSERT_EQ(predictions.size(), 2u);
    for (const auto& q : predictions) {
        ASSERT_EQ(q.probabilities.size(), 5u);
        double sum = 0, expected = 0;
        for (std::size_t k = 0; k < 5; ++k) {
            sum += q.probabilities[k];
            expected += (k + 1) * q.probabilities[k];
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
        EXPECT_NEAR(q.expected, expected, 1e-12);
        EXPECT_GT(q.expected_se, 0.0);
        EXPECT_LT(q.ci_low, q.expected);
        EXPECT_GT(q.ci_high, q.expected);
    }
    // warm at half a contact: P(Y <= 1) = F(θ_1 − β_warm − β_contact / 2).
    const double eta = fit.beta[0] + 0.5 * fit.beta[1];
    EXPECT_NEAR(predictions[1].probabilities[0], 1.0 / (1.0 + std::exp(-(fit.thresholds[0] - eta))), 1e-12);
    EXPECT_GT(predictions[1].expected, predictions[0].expected + 1.0);  // warm wine is rated more bitter
    EXPECT_THROW(stats::predictLevels(model, fit, "bottle"), ParameterError);
}

// ΔRank: subjective rank minus objective rank, 1 the best on each side, ties as R's rank().
TEST(StudyInference, RankDifferences) {
    // Ratings (higher better) 4.1, 3.2, 5.0, 3.2; errors (lower better) 1.0, 3.0, 2.0, 0.5 cm.
    EXPECT_EQ(stats::bestFirstRanks({4.1, 3.2, 5.0, 3.2}, true), (std::vector<double>{2, 3.5, 1, 3.5}));
    EXPECT_EQ(stats::bestFirstRanks({1.0, 3.0, 2.0, 0.5}, false), (std::vector<double>{2, 4, 3, 1}));
    EXPECT_EQ(stats::rankDifferences({4.1, 3.2, 5.0, 3.2}, true, {1.0, 3.0, 2.0, 0.5}, false),
              (std::vector<double>{0, -0.5, -2, 2.5}));
    EXPECT_THROW(stats::rankDifferences({1, 2}, true, {1}, false), ParameterError);
    EXPECT_THROW(stats::bestFirstRanks({1, std::nan("")}, true), ParameterError);
}
