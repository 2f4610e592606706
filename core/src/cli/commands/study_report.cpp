// mrcompare study simulate|analyse|report: a synthetic study to look at, the paper's analysis of a
// study file (JSON), and its report (HTML with figures, and PDF) (docs/study-statistics.md).
#include "../command.h"
#include "../print_pdf.h"
#include "mrc/report/study_report.h"
#include "mrc/study/analysis.h"
#include "mrc/study/simulated_study.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

namespace mrc::cli {

namespace {

void addSimulate(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("simulate", "A realistic synthetic study (seeded), every answer simulated, to try the analysis and report");
    auto request = std::make_shared<study::SimulatedStudyRequest>();
    auto out = std::make_shared<std::string>();
    command->add_option("--out", *out, "The study file to write (.mrcstudy)")->required();
    command->add_option("--seed", request->seed, "Random seed: the same seed makes the same study")->capture_default_str();
    command->add_option("--participants", request->participants, "How many participants")->capture_default_str();
    command->add_option("--rooms", request->rooms, "Rooms, comma-separated")->delimiter(',')->capture_default_str();
    command->add_option("--design", request->design, "Condition order: latin or williams")->capture_default_str();
    command->callback([&context, request, out] {
        context.action = [&context, request, out] {
            if (request->participants < 1 || request->participants > 500) throw ParameterError("--participants takes 1 to 500");
            const std::int64_t answers = study::writeSimulatedStudy(*out, *request);
            if (context.json)
                context.out << nlohmann::json({{"study", *out}, {"answers", answers}, {"simulated", true}}).dump(2) << "\n";
            else
                context.out << "wrote " << *out << ": " << request->participants << " simulated participants, " << request->conditions.size()
                            << " reconstructions, " << request->rooms.size() << " rooms, " << answers << " answers (seed " << request->seed << ")\n";
            return 0;
        };
    });
}

struct AnalysisArguments {
    std::string file;
    int nagq = 1;
    double alpha = 0.05;
};

void addAnalysisOptions(CLI::App* command, AnalysisArguments& a) {
    command->add_option("study", a.file, "The study (.mrcstudy)")->required();
    command->add_option("--nagq", a.nagq, "Quadrature nodes: 1 = Laplace (the paper's), more = adaptive Gauss-Hermite")->capture_default_str();
    command->add_option("--alpha", a.alpha, "Significance level of the letters and stars (BH-adjusted p)")->capture_default_str();
}

study::StudyAnalysis analyse(const AnalysisArguments& a) {
    if (a.nagq < 1 || a.nagq > 50) throw ParameterError("--nagq takes 1 (Laplace) to 50 nodes, not " + std::to_string(a.nagq));
    if (!(a.alpha > 0 && a.alpha < 1)) throw ParameterError("--alpha must lie between 0 and 1");
    study::StudyDatabase db(a.file);
    study::AnalysisParams params;
    params.quadrature_nodes = a.nagq;
    params.alpha = a.alpha;
    return study::analyseStudy(db, params);
}

void addAnalyse(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("analyse", "The paper's analysis of a study: every model, test, contrast, score and rank statistic as JSON");
    auto a = std::make_shared<AnalysisArguments>();
    addAnalysisOptions(command, *a);
    command->callback([&context, a] {
        context.action = [&context, a] {
            context.out << study::toJson(analyse(*a)).dump(2) << "\n";
            return 0;
        };
    });
}

void addReport(CLI::App& parent, Context& context) {
    auto* command = parent.add_subcommand("report", "The study report: figures and tables per room and item (HTML, and PDF)");
    auto a = std::make_shared<AnalysisArguments>();
    auto html = std::make_shared<std::string>();
    auto pdf = std::make_shared<std::string>();
    addAnalysisOptions(command, *a);
    command->add_option("--html", *html, "HTML page to write (pictures go into NAME_files/ beside it)")->required();
    command->add_option("--pdf", *pdf, "PDF to print the page to");
    command->callback([&context, a, html, pdf] {
        context.action = [&context, a, html, pdf] {
            const study::StudyAnalysis analysis = analyse(*a);
            const auto outcome = report::writeStudyReport(analysis, *html);
            if (!pdf->empty()) printToPdf(*html, *pdf);
            for (const auto& note : analysis.notes) context.err << "mrcompare: note: " << note << "\n";
            int fitted = 0;
            for (const auto& item : analysis.items) fitted += item.ok() ? 1 : 0;
            if (context.json) {
                context.out << nlohmann::json({{"html", *html},
                                               {"pdf", pdf->empty() ? nlohmann::json(nullptr) : nlohmann::json(*pdf)},
                                               {"pictures", outcome.pictures},
                                               {"models", analysis.items.size()},
                                               {"models_fitted", fitted},
                                               {"notes", analysis.notes},
                                               {"simulated", analysis.simulated}})
                                   .dump(2)
                            << "\n";
                return 0;
            }
            context.out << "report: " << *html << " (" << fitted << " of " << analysis.items.size() << " models fitted, " << outcome.pictures.size()
                        << " figures)";
            if (!pdf->empty()) context.out << ", " << *pdf;
            context.out << "\n";
            return 0;
        };
    });
}

}  // namespace

void addStudyReportCommands(CLI::App& study, Context& context) {
    addSimulate(study, context);
    addAnalyse(study, context);
    addReport(study, context);
}

}  // namespace mrc::cli
