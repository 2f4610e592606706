#include "mrc/report/registration_report.h"

#include "../eval/plots.h"
#include "html.h"
#include "mrc/registration/residuals.h"
#include "mrc/render/gl_context.h"
#include "mrc/render/image.h"
#include "mrc/render/renderer.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "mrc/util/message_json.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace mrc::report {
namespace {

namespace fs = std::filesystem;

using html::escape;
using html::picture;

std::string row(const std::string& name, const std::string& value) {
    return "<tr><td style=\"padding-right:12px; color:#444444;\">" + escape(name) + "</td><td>" + value + "</td></tr>\n";
}

Eigen::Vector3d upAxis(const nlohmann::json& doc) {
    // Files read into the world frame (the document records how) are +y up; older documents say
    // their target frame's up in the anchor.
    if (doc.contains("target") && doc["target"].is_object() && doc["target"].contains("import")) return Eigen::Vector3d::UnitY();
    const std::string up = doc.contains("anchor") ? doc["anchor"].value("up_axis", std::string("+y")) : std::string("+y");
    if (up == "+z") return Eigen::Vector3d::UnitZ();
    if (up == "-y") return -Eigen::Vector3d::UnitY();
    return Eigen::Vector3d::UnitY();
}

// Whether a parameter belongs to a stage that ran: the coarse method's own group, the fine stage's
// when one ran, and everything shared (filters, features, fitness).
bool parameterUsed(const nlohmann::json& doc, const std::string& name) {
    const auto dot = name.find('.');
    if (dot == std::string::npos || !doc.contains("methods")) return true;
    const std::string group = name.substr(0, dot);
    const std::string coarse = doc["methods"].value("coarse", std::string()), fine = doc["methods"].value("fine", std::string());
    if (group == "tls") return coarse == "tls";
    if (group == "turbo") return coarse == "turbo";
    if (group == "ransac") return coarse == "ransac";
    if (group == "fgr") return coarse == "fgr";
    if (group == "features") return coarse != "none";
    if (group == "fine") return fine != "none";
    return true;
}

// Draws the source (placed) and the target; the source coloured by `residuals` when given, in
// orange otherwise; the target in blue (overlay) or light grey (under a residual map).
render::RenderImage renderPicture(render::Renderer& renderer, const AssetData& source, const AssetData& target, const Transform& transform,
                                  const std::vector<float>* residuals, double range_m, const render::View& view) {
    std::vector<render::ObjectId> ids;
    auto add = [&](const AssetData& data, const Eigen::Matrix4d& placement, bool is_source) {
        render::ObjectId id = 0;
        const Eigen::Vector3f colour = is_source ? render::kOverlaySourceColour
                                       : residuals ? Eigen::Vector3f(0.7f, 0.7f, 0.7f)
                                                   : render::kOverlayTargetColour;
        if (const auto* splats = std::get_if<GaussianCloud>(&data)) {
            id = renderer.upload(*splats);
            render::SplatStyle style;
            if (is_source && residuals) {
                style.mode = render::ColourMode::Scalar;
                style.scalar = *residuals;
                style.scalar_max = static_cast<float>(range_m);
            } else {
                style.mode = render::ColourMode::Tint;
                style.tint = colour;
                style.opacity = is_source ? 0.35f : 1.0f;  // the scan's blue shows through the overlaid source
            }
            renderer.setStyle(id, style);
        } else {
            id = std::holds_alternative<TriangleMesh>(data) ? renderer.upload(std::get<TriangleMesh>(data)) : renderer.upload(std::get<PointCloud>(data));
            render::GeometryStyle style;
            if (is_source && residuals) {
                style.mode = render::GeometryColour::Scalar;
                style.scalar = *residuals;
                style.scalar_max = static_cast<float>(range_m);
            } else {
                style.mode = render::GeometryColour::Uniform;
                style.colour = colour;
            }
            // Under an overlay the scan's points are the larger: both colours stay in sight where they meet.
            style.point_size = is_source ? (residuals ? 2.5f : 1.5f) : (residuals ? 1.5f : 3.0f);
            renderer.setStyle(id, style);
        }
        renderer.setModelTransform(id, placement);
        ids.push_back(id);
    };
    add(target, Eigen::Matrix4d::Identity(), false);
    add(source, transform.matrix(), true);
    render::RenderImage image = renderer.renderToImage(view, Eigen::Vector3f(1.0f, 1.0f, 1.0f));
    for (const auto id : ids) renderer.remove(id);
    return image;
}

}  // namespace

ReportOutcome writeRegistrationReport(const nlohmann::json& doc, const ReportInputs& inputs, const std::string& html_path,
                                      const ReportOptions& options) {
    if (!doc.is_object() || doc.value("schema", std::string()) != "mrcompare.registration/1")
        throw ParameterError("a report needs a registration result document (schema mrcompare.registration/1)");
    if (options.picture_width_px < 64 || options.picture_height_px < 64 || options.picture_width_px > 8192 || options.picture_height_px > 8192)
        throw ParameterError("report pictures must be 64..8192 pixels each way");
    if (!(options.residual_range_m > 0)) throw ParameterError("the residual range must be positive");
    ReportOutcome outcome;
    const ReportLanguage& L = options.language;
    auto num = [&](double v, int decimals) { return L.number(v, decimals); };
    const fs::path html(html_path);
    const std::string folder_name = html.stem().string() + "_files";
    const fs::path folder = html.parent_path() / folder_name;
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw FileError(folder.string(), "cannot create the pictures' folder: " + error.message());

    const Transform transform = transformFromJson(doc.at("transform"));
    const bool valid = doc.at("verdict").at("valid").get<bool>();
    const auto& verdict = doc.at("verdict");
    const std::vector<Message> reasons = messagesOrTexts(verdict, "reasons", "reason_messages", "verdict");
    const auto& metrics = doc.at("metrics");

    // Residuals and pictures need the data.
    std::vector<float> residuals;
    registration::Residuals stats;
    bool have_residuals = false;
    if (inputs.source && inputs.target) {
        registration::ResidualParams params;
        params.max_distance_m = static_cast<float>(std::max(0.5, options.residual_range_m * 2));
        stats = registration::computeResiduals(positionsOf(*inputs.source), transform, asPointCloud(*inputs.target), params);
        residuals = stats.distance_m;
        have_residuals = true;
        eval::plots::Histogram h;
        h.title = L.phrase("RegistrationReport", "Distance of each source point to the scan");
        h.x_label = L.phrase("RegistrationReport", "cm");
        h.y_label = L.phrase("RegistrationReport", "points");
        h.x_max = options.residual_range_m * 100;
        h.marks = {1, 2, 5};
        h.ramp_colours = true;
        for (const auto count : registration::residualHistogram(residuals, options.residual_range_m, 50)) h.counts.push_back(count);
        eval::plots::writeHistogram((folder / "residual_histogram.png").string(), h);
        outcome.pictures.push_back((folder / "residual_histogram.png").string());
        eval::plots::writeColourBar((folder / "residual_colour_bar.png").string(),
                                    L.phrase("RegistrationReport", "distance to the nearest scan point, cm"),
                                    options.residual_range_m * 100);
        outcome.pictures.push_back((folder / "residual_colour_bar.png").string());
    } else {
        outcome.warnings.push_back(L.phrase("RegistrationReport", "the source or target file is not available: no pictures and no residual map"));
    }
    const auto& history = doc.value("fine_history", nlohmann::json::array());
    if (!history.empty()) {
        eval::plots::LineChart cost, inliers;
        cost.title = L.phrase("RegistrationReport", "Fine stage: cost");
        inliers.title = L.phrase("RegistrationReport", "Fine stage: inliers");
        cost.x_label = inliers.x_label = L.phrase("RegistrationReport", "iteration");
        eval::plots::Series c{L.phrase("RegistrationReport", "cost"), {230, 120, 40}, {}, {}},
            in{L.phrase("RegistrationReport", "inliers"), {60, 140, 220}, {}, {}};
        const std::size_t n = history.size(), every = std::max<std::size_t>(1, n / 6);
        for (std::size_t i = 0; i < n; ++i) {
            c.mean.push_back(history[i].at("cost").get<double>());
            in.mean.push_back(history[i].at("inliers").get<double>());
            const std::string label = i % every == 0 || i + 1 == n ? std::to_string(i + 1) : "";
            cost.x_labels.push_back(label);
            inliers.x_labels.push_back(label);
        }
        cost.series = {c};
        inliers.series = {in};
        eval::plots::writeLineCharts((folder / "convergence.png").string(), {cost, inliers});
        outcome.pictures.push_back((folder / "convergence.png").string());
    }
    bool have_renders = false;
    if (have_residuals) {
        try {
            render::HeadlessGlContext gl;  // throws saying what is missing (no EGL, no GL 4.5)
            render::Renderer renderer;
            Eigen::AlignedBox3d bounds = placedBounds(positionsOf(*inputs.target));
            bounds.extend(placedBounds(positionsOf(*inputs.source), transform.matrix()));
            const render::View view = render::autoView(bounds, options.picture_width_px, options.picture_height_px, upAxis(doc));
            render::writePng((folder / "overlay.png").string(), renderPicture(renderer, *inputs.source, *inputs.target, transform, nullptr, 0, view));
            render::writePng((folder / "residual_map.png").string(),
                             renderPicture(renderer, *inputs.source, *inputs.target, transform, &residuals, options.residual_range_m, view));
            outcome.pictures.push_back((folder / "overlay.png").string());
            outcome.pictures.push_back((folder / "residual_map.png").string());
            have_renders = true;
        } catch (const Error& e) {
            outcome.warnings.push_back(fill(L.phrase("RegistrationReport", "no overlay or residual-map picture: %1"), {e.what()}));
        }
    }

    // The page. Qt's rich text understands this subset of HTML 4 and CSS (tables, images, page
    // breaks), so the same page prints to PDF.
    std::ostringstream page;
    const std::time_t now = std::time(nullptr);
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    const double fitness = metrics.value("fitness", 0.0), rmse = metrics.value("inlier_rmse_m", 0.0);
    // "with doubts": valid, with warnings; "doubtful": the verdict's own status, a pose that cannot
    // be told apart from a wrong one (a slide along walls), not valid.
    const bool with_doubts = valid && !reasons.empty();
    const bool doubtful = !valid && doc.at("verdict").value("status", std::string()) == "doubtful";
    const std::string title = L.phrase("RegistrationReport", "Registration report");
    page << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escape(title) << "</title></head>\n"
         << "<body style=\"font-family: sans-serif; font-size: 10pt;\">\n"
         << "<h1>" << escape(title) << "</h1>\n<p>MR-Compare Studio, " << stamp << "</p>\n";
    for (const auto& note : inputs.notes) page << "<p style=\"color:#a04000;\">" << escape(note) << "</p>\n";
    for (const auto& warning : outcome.warnings)
        page << "<p style=\"color:#a04000;\">" << escape(fill(L.phrase("RegistrationReport", "Note: %1"), {warning})) << "</p>\n";
    const std::string colour = doubtful || with_doubts ? "#fbe3b3" : !valid ? "#f4c7c3" : "#c8e6c9";
    page << "<table width=\"100%\" cellpadding=\"8\" style=\"background-color:" << colour << ";\"><tr><td><span style=\"font-size:16pt;\"><b>"
         << escape(doubtful      ? L.phrase("RegistrationReport", "Doubtful: the pose may be wrong")
                   : !valid      ? L.phrase("RegistrationReport", "Registration failed")
                   : with_doubts ? L.phrase("RegistrationReport", "Registered, with doubts")
                                 : L.phrase("RegistrationReport", "Registered"))
         << "</b></span><br>"
         << escape(fill(L.phrase("RegistrationReport", "%1 % of the source within %2 cm of the scan, inlier RMSE %3 cm"),
                        {num(fitness * 100, 1), num(metrics.value("fitness_distance_m", 0.05) * 100, 1), num(rmse * 100, 2)}));
    if (have_residuals)
        page << "<br>"
             << escape(fill(L.phrase("RegistrationReport", "Residuals: %1 % within 1 cm, %2 % within 2 cm, %3 % within 5 cm; median %4 cm"),
                            {num(stats.within_1cm * 100, 1), num(stats.within_2cm * 100, 1), num(stats.within_5cm * 100, 1), num(stats.median_m * 100, 2)}));
    for (const auto& reason : reasons) page << "<br>&#8226; " << escape(reason.text(L));
    page << "</td></tr></table>\n";

    page << "<h2>" << escape(L.phrase("RegistrationReport", "Inputs")) << "</h2>\n<table cellpadding=\"2\">\n";
    for (const char* which : {"source", "target"}) {
        if (!doc.contains(which)) continue;
        const auto& f = doc.at(which);
        page << row(which == std::string("source") ? L.phrase("RegistrationReport", "Source") : L.phrase("RegistrationReport", "Target"),
                    escape(f.value("path", std::string())) + "<br><small>" + escape(f.value("format", std::string())) + ", " +
                        escape(f.value("kind", std::string())) + ", " + escape(f.value("content_hash", std::string())) +
                        (f.contains("import") && f["import"].is_object()
                             ? "<br>" + escape(fill(L.phrase("RegistrationReport", "read as %1, up %2 (%3)"),
                                                    {f["import"].value("units", std::string("m")), f["import"].value("up_axis", std::string("+y")),
                                                     messageOrText(f["import"], "up_reason", "up_reason_message", "import").text(L)}))
                             : std::string()) +
                        "</small>");
    }
    if (doc.contains("counts")) {
        const auto& c = doc.at("counts");
        page << row(L.phrase("RegistrationReport", "Points"),
                    escape(fill(L.phrase("RegistrationReport", "%1 source (%2 after filters), %3 target (%4 after filters)"),
                                {std::to_string(c.value("source_points", 0)), std::to_string(c.value("source_after_filters", 0)),
                                 std::to_string(c.value("target_points", 0)), std::to_string(c.value("target_after_filters", 0))})));
    }
    if (doc.contains("anchor"))
        page << row(L.phrase("RegistrationReport", "Anchored to"),
                    escape(fill(L.phrase("RegistrationReport", "%1 %2, up %3"),
                                {doc["anchor"].value("kind", std::string()),
                                 doc["anchor"].value("name", std::string()) + (doc["anchor"].contains("uuid") ? " " + doc["anchor"]["uuid"].get<std::string>() : ""),
                                 doc["anchor"].value("up_axis", std::string("+y"))})));
    page << "</table>\n<h2>" << escape(L.phrase("RegistrationReport", "Transform (source to target, metres)"))
         << "</h2>\n<table cellpadding=\"2\" style=\"font-family: monospace;\">\n";
    const Eigen::Matrix4d m = transform.matrix();
    for (int r = 0; r < 4; ++r) {
        page << "<tr>";
        for (int c = 0; c < 4; ++c) page << "<td align=\"right\" style=\"padding-right:10px;\">" << num(m(r, c), 6) << "</td>";
        page << "</tr>\n";
    }
    const auto q = transform.quaternionWxyz();
    page << "</table>\n<p>"
         << escape(fill(L.phrase("RegistrationReport", "Quaternion (w, x, y, z) %1; translation %2 m"),
                        {num(q[0], 6) + "; " + num(q[1], 6) + "; " + num(q[2], 6) + "; " + num(q[3], 6),
                         num(transform.translation().x(), 4) + "; " + num(transform.translation().y(), 4) + "; " + num(transform.translation().z(), 4)}))
         << "</p>\n";
    if (doc.contains("methods")) {
        std::string clique;
        if (metrics.value("max_clique", 0) > 0)
            clique = fill(metrics.value("max_clique_exact", false) ? L.phrase("RegistrationReport", "; max clique %1 (exact)")
                                                                   : L.phrase("RegistrationReport", "; max clique %1 (the exact search hit its time budget: the best found)"),
                          {std::to_string(metrics.value("max_clique", 0))});
        page << "<p>"
             << escape(fill(L.phrase("RegistrationReport", "Methods: coarse %1, fine %2; %3 correspondences, %4 coarse inliers%5."),
                            {doc["methods"].value("coarse", std::string()), doc["methods"].value("fine", std::string()),
                             std::to_string(metrics.value("correspondences", 0)), std::to_string(metrics.value("coarse_inliers", 0)), clique}))
             << "</p>\n";
    }
    if (doc.contains("timings_s")) {
        std::string stages;
        for (const auto& [stage, seconds] : doc.at("timings_s").items()) stages += " " + stage + " " + num(seconds.get<double>(), 3) + " s;";
        page << "<p>" << escape(fill(L.phrase("RegistrationReport", "Time:%1"), {stages})) << "</p>\n";
    }
    if (have_renders)
        page << picture(folder_name, "overlay.png",
                        L.phrase("RegistrationReport",
                                 "Overlay: the registered source in orange, see-through, over the scan in blue; where they coincide the two mix"),
                        560);

    page << "<h2 style=\"page-break-before: always;\">" << escape(L.phrase("RegistrationReport", "Residuals and convergence")) << "</h2>\n";
    if (have_renders) {
        page << picture(folder_name, "residual_map.png",
                        L.phrase("RegistrationReport",
                                 "Residual map: each source point by its distance to the nearest scan point (the scan in grey), on the scale below"),
                        560);
        page << picture(folder_name, "residual_colour_bar.png", "", 560);
    }
    if (have_residuals) {
        // The caption names the marks the chart draws: those inside its range.
        std::string marks;
        for (const double mark : {1.0, 2.0, 5.0})
            if (mark < options.residual_range_m * 100) marks += (marks.empty() ? "" : ", ") + num(mark, 0);
        const std::string last = num(options.residual_range_m * 100, 1);
        page << picture(folder_name, "residual_histogram.png",
                        marks.empty() ? fill(L.phrase("RegistrationReport", "Residual histogram; the last bar holds %1 cm and beyond"), {last})
                                      : fill(L.phrase("RegistrationReport", "Residual histogram (dashed: %1 cm); the last bar holds %2 cm and beyond"),
                                             {marks, last}),
                        520);
    }
    if (!history.empty()) page << picture(folder_name, "convergence.png", L.phrase("RegistrationReport", "Fine stage: cost and inliers per iteration"), 600);
    else page << "<p>" << escape(L.phrase("RegistrationReport", "No fine stage ran.")) << "</p>\n";

    page << "<h2 style=\"page-break-before: always;\">" << escape(L.phrase("RegistrationReport", "Parameters")) << "</h2>\n<p>"
         << escape(fill(L.phrase("RegistrationReport", "The settings of the stages that ran (%1); the others' are in the result document."),
                        {doc.contains("methods") ? doc["methods"].value("coarse", std::string("?")) + " + " + doc["methods"].value("fine", std::string("?"))
                                                 : L.phrase("RegistrationReport", "methods not recorded")}))
         << "</p>\n<table cellpadding=\"1\">\n";
    if (doc.contains("parameter_values"))
        for (const auto& [name, value] : doc.at("parameter_values").items()) {
            if (!parameterUsed(doc, name)) continue;
            std::string shown = value.dump();
            if (name == "source.tau" && value.is_number() && value.get<double>() < 0)
                shown = doc.contains("metrics") && doc["metrics"].contains("tau_used")
                            ? fill(L.phrase("RegistrationReport", "auto (the median ρ: %1 used)"), {num(doc["metrics"]["tau_used"].get<double>(), 4)})
                            : L.phrase("RegistrationReport", "auto (the median ρ)");
            page << row(name, escape(shown));
        }
    else if (doc.contains("parameters"))
        for (const auto& [group, values] : doc.at("parameters").items()) page << row(group, escape(values.dump()));
    page << "</table>\n</body></html>\n";
    writeFileAtomically(html_path, [&](std::ostream& out) { out << page.str(); });
    return outcome;
}

}  // namespace mrc::report
