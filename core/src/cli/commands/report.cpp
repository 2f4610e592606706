// mrcompare report RESULT.json --html out.html [--pdf out.pdf]: the registration report without a
// window. The HTML and its pictures come from core (offscreen rendering); the PDF is Qt's printing
// of that page, done by mrcompare-pdf beside this program (built with the studio).
#include "../command.h"
#include "../print_pdf.h"
#include "mrc/io/world_import.h"
#include "mrc/io/load.h"
#include "mrc/report/registration_report.h"
#include "mrc/util/error.h"
#include "mrc/util/hash.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace mrc::cli {

namespace fs = std::filesystem;

void addReportCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("report", "Registration report (HTML with pictures, and PDF) from a result JSON");
    struct Arguments {
        std::string result, html, pdf, size = "1200x800";
        double range_cm = 5.0;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("result", a->result, "Registration result JSON (mrcompare register --out, or the studio's export)")->required();
    command->add_option("--html", a->html, "HTML page to write (pictures go into NAME_files/ beside it)")->required();
    command->add_option("--pdf", a->pdf, "PDF to print the page to");
    command->add_option("--size", a->size, "Picture size WIDTHxHEIGHT")->capture_default_str();
    command->add_option("--range-cm", a->range_cm, "Residual map: the colour ramp ends at this distance, cm")->capture_default_str();
    command->callback([&context, a] {
        context.action = [&context, a] {
            const nlohmann::json doc = document::readResultDocument(a->result);
            report::ReportOptions options;
            const auto x = a->size.find('x');
            try {
                options.picture_width_px = std::stoi(a->size.substr(0, x));
                options.picture_height_px = std::stoi(a->size.substr(x + 1));
            } catch (...) {
                throw ParameterError("--size must be WIDTHxHEIGHT (got '" + a->size + "')");
            }
            if (x == std::string::npos) throw ParameterError("--size must be WIDTHxHEIGHT (got '" + a->size + "')");
            options.residual_range_m = a->range_cm / 100.0;
            // The inputs as the document names them (relative to it when relative); a changed file is
            // still used, with a note.
            report::ReportInputs inputs;
            std::vector<io::LoadResult> loaded;
            loaded.reserve(2);
            for (const char* which : {"source", "target"}) {
                if (!doc.is_object() || !doc.contains(which) || !doc[which].contains("path")) {
                    inputs.notes.push_back(std::string("the document names no ") + which + " file");
                    continue;
                }
                fs::path path = doc[which]["path"].get<std::string>();
                if (path.is_relative()) path = fs::path(a->result).parent_path() / path;
                try {
                    // A document from before the world frame (no `import`) relates the files' own coordinates.
                    loaded.push_back(doc[which].contains("import")
                                         ? io::loadIntoWorld(path.string(), document::loadOptionsFromFacts(path.string(), doc[which]))
                                         : io::load(path.string()));
                    if (doc[which].contains("content_hash") && contentHashOfFile(path.string()) != doc[which]["content_hash"].get<std::string>())
                        inputs.notes.push_back(std::string("the ") + which + " file " + path.string() + " changed since the registration");
                    (std::string(which) == "source" ? inputs.source : inputs.target) = &loaded.back().data;
                } catch (const Error& e) {
                    inputs.notes.push_back(std::string("the ") + which + " file could not be read: " + e.what());
                }
            }
            const report::ReportOutcome outcome = report::writeRegistrationReport(doc, inputs, a->html, options);
            for (const auto& note : inputs.notes) context.err << "mrcompare: warning: " << note << "\n";
            for (const auto& warning : outcome.warnings) context.err << "mrcompare: warning: " << warning << "\n";
            if (!a->pdf.empty()) printToPdf(a->html, a->pdf);
            if (context.json) {
                nlohmann::json summary = {{"html", a->html}, {"pictures", outcome.pictures},
                                          {"pdf", a->pdf.empty() ? nlohmann::json(nullptr) : nlohmann::json(a->pdf)},
                                          {"warnings", outcome.warnings}, {"notes", inputs.notes}};
                context.out << summary.dump(2) << "\n";
                return 0;
            }
            context.out << "report: " << a->html << " (" << outcome.pictures.size() << " pictures)";
            if (!a->pdf.empty()) context.out << ", " << a->pdf;
            context.out << "\n";
            return 0;
        };
    });
}

}  // namespace mrc::cli
