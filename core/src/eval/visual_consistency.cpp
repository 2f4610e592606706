#include "mrc/eval/visual_consistency.h"

#include "image_folder.h"
#include "mrc/io/image.h"
#include "mrc/metrics/image_metrics.h"
#include "mrc/metrics/ssim.h"
#include "mrc/util/atomic_file.h"
#include "mrc/util/error.h"
#include "plot_drawing.h"

#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>

namespace mrc::eval {

namespace fs = std::filesystem;

namespace {

// An image as RGB (alpha dropped, grey repeated), and its alpha as a coverage mask when it has one.
Image asRgb(const Image& in, std::vector<std::uint8_t>* alpha) {
    if (in.channels == 3) return in;
    Image out{in.width, in.height, 3,
              std::vector<std::uint8_t>(static_cast<std::size_t>(in.width) * in.height * 3), in.source};
    if (alpha && in.channels == 4) alpha->resize(static_cast<std::size_t>(in.width) * in.height);
    for (std::size_t p = 0; p < static_cast<std::size_t>(in.width) * in.height; ++p) {
        const std::uint8_t* s = in.pixels.data() + p * in.channels;
        for (int c = 0; c < 3; ++c) out.pixels[p * 3 + c] = in.channels < 3 ? s[0] : s[c];
        if (alpha && in.channels == 4) (*alpha)[p] = s[3] > 0 ? 255 : 0;
    }
    return out;
}

Image crop(const Image& in, int x0, int y0, int w, int h) {
    Image out{w, h, in.channels, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * in.channels),
              in.source};
    for (int r = 0; r < h; ++r)
        std::copy_n(in.pixels.data() + (static_cast<std::size_t>(r + y0) * in.width + x0) * in.channels,
                    static_cast<std::size_t>(w) * in.channels,
                    out.pixels.data() + static_cast<std::size_t>(r) * w * in.channels);
    return out;
}

std::vector<std::uint8_t> cropMask(const std::vector<std::uint8_t>& m, int width, int x0, int y0, int w,
                                   int h) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h);
    for (int r = 0; r < h; ++r)
        std::copy_n(m.data() + static_cast<std::size_t>(r + y0) * width + x0, w,
                    out.data() + static_cast<std::size_t>(r) * w);
    return out;
}

// The shift (dx, dy) of the render against the image, within ±range, with the least mean squared
// difference over the overlap (and the mask): render pixel (x, y) compares with image (x+dx, y+dy).
std::pair<int, int> bestShift(const Image& render, const Image& image, const std::vector<std::uint8_t>* mask,
                              int range) {
    cv::Mat a(render.height, render.width, CV_8UC3, const_cast<std::uint8_t*>(render.pixels.data()));
    cv::Mat b(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
    cv::Mat ga, gb;
    cv::cvtColor(a, ga, cv::COLOR_RGB2GRAY);
    cv::cvtColor(b, gb, cv::COLOR_RGB2GRAY);
    ga.convertTo(ga, CV_32F);
    gb.convertTo(gb, CV_32F);
    cv::Mat keep = mask ? cv::Mat(render.height, render.width, CV_8U, const_cast<std::uint8_t*>(mask->data()))
                        : cv::Mat();
    double best = INFINITY;
    std::pair<int, int> shift{0, 0};
    for (int dy = -range; dy <= range; ++dy)
        for (int dx = -range; dx <= range; ++dx) {
            const int x0 = std::max(0, -dx), y0 = std::max(0, -dy), w = render.width - std::abs(dx),
                      h = render.height - std::abs(dy);
            if (w < render.width / 2 || h < render.height / 2) continue;
            cv::Mat diff;
            cv::absdiff(ga(cv::Rect(x0, y0, w, h)), gb(cv::Rect(x0 + dx, y0 + dy, w, h)), diff);
            diff = diff.mul(diff);
            const double mse =
                keep.empty() ? cv::mean(diff)[0] : cv::mean(diff, keep(cv::Rect(x0, y0, w, h)))[0];
            if (mse < best - 1e-12 ||
                (std::fabs(mse - best) <= 1e-12 &&
                 std::abs(dx) + std::abs(dy) < std::abs(shift.first) + std::abs(shift.second))) {
                best = mse;
                shift = {dx, dy};
            }
        }
    return shift;
}

std::string number(double v) {
    if (!std::isfinite(v)) return v > 0 ? "inf" : "NA";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

// FLIP's error as a picture (the charts' ramp in 256 steps), uncovered pixels grey.
cv::Mat flipPicture(const metrics::FlipResult& f, const std::vector<std::uint8_t>* mask) {
    static const std::array<cv::Vec3b, 256> colours = [] {
        std::array<cv::Vec3b, 256> table{};
        for (int k = 0; k < 256; ++k) {
            const cv::Scalar s = plots::draw::ramp(k / 255.0);
            table[static_cast<std::size_t>(k)] =
                cv::Vec3b(static_cast<std::uint8_t>(s[0]), static_cast<std::uint8_t>(s[1]),
                          static_cast<std::uint8_t>(s[2]));
        }
        return table;
    }();
    cv::Mat out(f.height, f.width, CV_8UC3);
    for (int r = 0; r < f.height; ++r) {
        cv::Vec3b* row = out.ptr<cv::Vec3b>(r);
        for (int c = 0; c < f.width; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * f.width + c;
            row[c] = mask && !(*mask)[i] ? cv::Vec3b(128, 128, 128)
                                         : colours[static_cast<std::size_t>(
                                               std::lround(std::clamp(f.error[i], 0.0f, 1.0f) * 255.0f))];
        }
    }
    return out;
}

struct Job {
    std::string reconstruction, view, render, image, mask;
};

}  // namespace

VisualReport evaluateVisualConsistency(const std::vector<ReconstructionRenders>& reconstructions,
                                       const std::string& images_folder, const std::string& masks_folder,
                                       const std::string& out_folder, const VisualParams& params) {
    if (reconstructions.empty()) throw ParameterError("no renders to evaluate (--renders NAME=FOLDER)");
    if (params.shift_px < 0 || params.shift_px > 64)
        throw ParameterError("the shift search takes 0 to 64 pixels");
    VisualReport report;
    const auto images = detail::imagesByName(images_folder, report.problems);
    const auto masks = masks_folder.empty() ? std::map<std::string, std::string>()
                                            : detail::imagesByName(masks_folder, report.problems);
    std::vector<Job> jobs;
    for (const ReconstructionRenders& r : reconstructions) {
        const auto renders = detail::imagesByName(r.folder, report.problems);
        for (const auto& [view, render] : renders) {
            auto image = images.find(view);
            if (image == images.end()) {
                report.problems.push_back(render + ": no image named " + view + " in " + images_folder +
                                          "; not compared");
                continue;
            }
            auto mask = masks.find(view);
            jobs.push_back(
                {r.name, view, render, image->second, mask == masks.end() ? std::string() : mask->second});
        }
        for (const auto& [view, image] : images)
            if (!renders.count(view))
                report.problems.push_back(image + ": no render of " + r.name + " named " + view + " in " +
                                          r.folder);
    }
    std::error_code error;
    fs::create_directories(out_folder, error);
    if (!fs::is_directory(out_folder)) throw FileError(out_folder, "cannot make the output folder");

    std::vector<metrics::LearnedMetric> learned;  // loaded once; each runs one comparison at a time
    for (const auto& model : params.learned) learned.emplace_back(model);
    std::vector<ViewScores> scores(jobs.size());
    std::vector<std::string> job_problems(jobs.size());
    std::vector<char> done(jobs.size(), 0);  // not vector<bool>: the workers write neighbouring elements
    std::mutex folders;
    // A view's image is read and prepared for FLIP once, for all the reconstructions rendered there.
    std::map<std::string, std::vector<std::size_t>> by_view;
    for (std::size_t k = 0; k < jobs.size(); ++k) by_view[jobs[k].view].push_back(k);
    std::vector<const std::vector<std::size_t>*> views;
    for (const auto& [view, list] : by_view) views.push_back(&list);
    tbb::parallel_for(std::size_t(0), views.size(), [&](std::size_t v) {
        Image image;
        std::unique_ptr<metrics::FlipReference> reference;
        std::string image_problem;
        try {
            image = asRgb(io::readImage(jobs[views[v]->front()].image), nullptr);
            reference = std::make_unique<metrics::FlipReference>(image, params.flip);
        } catch (const Error& e) {
            image_problem = e.what();
        }
        for (const std::size_t k : *views[v]) {
            const Job& job = jobs[k];
            try {
                if (!reference) throw FileError(job.image, image_problem);
                std::vector<std::uint8_t> coverage;
                const Image render = asRgb(io::readImage(job.render), &coverage);
                if (render.width != image.width || render.height != image.height)
                    throw ParameterError(job.render + " is " + std::to_string(render.width) + "x" +
                                         std::to_string(render.height) + ", " + job.image + " " +
                                         std::to_string(image.width) + "x" + std::to_string(image.height) +
                                         ": render each view at its image's size");
                if (!job.mask.empty()) {
                    const Image m = io::readImage(job.mask);
                    if (m.width != render.width || m.height != render.height)
                        throw ParameterError(job.mask + " is " + std::to_string(m.width) + "x" +
                                             std::to_string(m.height) + ", its render " +
                                             std::to_string(render.width) + "x" +
                                             std::to_string(render.height));
                    coverage.assign(static_cast<std::size_t>(m.width) * m.height, 0);
                    for (std::size_t p = 0; p < coverage.size(); ++p)
                        coverage[p] = m.pixels[p * m.channels] ? 255 : 0;
                }
                const bool partial = !coverage.empty() && std::any_of(coverage.begin(), coverage.end(),
                                                                      [](std::uint8_t v) { return v == 0; });
                const std::vector<std::uint8_t>* mask = partial ? &coverage : nullptr;
                ViewScores& s = scores[k];
                s.reconstruction = job.reconstruction;
                s.view = job.view;
                s.render = job.render;
                s.image = job.image;
                s.pixels = mask ? static_cast<int>(std::count(coverage.begin(), coverage.end(), 255))
                                : render.width * render.height;
                if (s.pixels == 0)
                    throw ParameterError(job.render + ": the render covers no pixel of the view");
                s.psnr_db = metrics::psnr(render, image, mask);
                // MS-SSIM has no masked form (NaN for a partly covered render, which would be compared with
                // its background).
                const metrics::SsimScores structural = metrics::ssimScores(image, render, {}, mask);
                s.ssim = structural.ssim;
                s.ms_ssim = structural.ms_ssim;
                const metrics::FlipResult f = reference->compare(render, mask);
                s.flip = f.mean;
                if (params.write_maps) {
                    const fs::path folder = fs::path(out_folder) / "flip" / job.reconstruction;
                    {
                        std::lock_guard<std::mutex> lock(folders);
                        fs::create_directories(folder);
                    }
                    s.flip_map = (folder / (job.view + ".png")).string();
                    // Fast PNG compression (run-length strategy): a map is looked at, not archived, and
                    // deflating a 4.5-megapixel map at the default level took longer than computing FLIP.
                    if (!cv::imwrite(s.flip_map, flipPicture(f, mask),
                                     {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY,
                                      cv::IMWRITE_PNG_STRATEGY_RLE}))
                        throw FileError(s.flip_map, "cannot write the FLIP map");
                }
                for (const auto& metric : learned)
                    s.learned[metric.model().name] = metric.compare(image, render);
                if (params.shift_px > 0) {
                    const auto [dx, dy] = bestShift(render, image, mask, params.shift_px);
                    const int x0 = std::max(0, -dx), y0 = std::max(0, -dy), w = render.width - std::abs(dx),
                              h = render.height - std::abs(dy);
                    const Image r = crop(render, x0, y0, w, h), i = crop(image, x0 + dx, y0 + dy, w, h);
                    std::vector<std::uint8_t> m;
                    if (mask) m = cropMask(coverage, render.width, x0, y0, w, h);
                    s.shift_x_px = dx;
                    s.shift_y_px = dy;
                    s.shifted_psnr_db = metrics::psnr(r, i, mask ? &m : nullptr);
                    s.shifted_ssim = metrics::ssim(i, r, {}, mask ? &m : nullptr);
                    s.shifted_flip = metrics::flip(i, r, params.flip, mask ? &m : nullptr).mean;
                }
                done[k] = 1;
            } catch (const Error& e) {
                job_problems[k] = e.what();
            }
        }
    });
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        if (done[k])
            report.views.push_back(scores[k]);
        else
            report.problems.push_back(job_problems[k] + " (" + jobs[k].reconstruction + ", view " +
                                      jobs[k].view + "; not compared)");
    }
    if (report.views.empty()) {
        std::string message = "no view could be compared:";
        for (const auto& p : report.problems) message += "\n  - " + p;
        throw ParameterError(message);
    }

    // Mean ± SD per reconstruction and metric.
    struct MetricOf {
        const char* name;
        bool higher_is_better, shifted;
        double ViewScores::*value;
    };
    const std::vector<MetricOf> metrics_list = {{"psnr_db", true, false, &ViewScores::psnr_db},
                                                {"ssim", true, false, &ViewScores::ssim},
                                                {"ms_ssim", true, false, &ViewScores::ms_ssim},
                                                {"flip", false, false, &ViewScores::flip},
                                                {"shifted_psnr_db", true, true, &ViewScores::shifted_psnr_db},
                                                {"shifted_ssim", true, true, &ViewScores::shifted_ssim},
                                                {"shifted_flip", false, true, &ViewScores::shifted_flip}};
    // Mean ± SD (n − 1) of one reconstruction's values of one metric, when it has any.
    const auto summarise = [&](const std::string& reconstruction, const std::string& metric,
                               bool higher_is_better, const std::vector<double>& values) {
        if (values.empty()) return;
        MetricSummary s{reconstruction, metric,          static_cast<int>(values.size()), 0,
                        std::nan(""),   higher_is_better};
        s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
        if (values.size() > 1) {
            double ss = 0;
            for (double v : values) ss += (v - s.mean) * (v - s.mean);
            s.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
        }
        report.summary.push_back(s);
    };
    for (const ReconstructionRenders& r : reconstructions) {
        for (const MetricOf& m : metrics_list) {
            if (m.shifted && params.shift_px == 0) continue;
            std::vector<double> values;
            for (const ViewScores& v : report.views)
                if (v.reconstruction == r.name && !std::isnan(v.*(m.value)))
                    values.push_back(v.*(m.value));  // PSNR may be +inf: identical
            summarise(r.name, m.name, m.higher_is_better, values);
        }
        for (const auto& model : params.learned) {
            std::vector<double> values;
            for (const ViewScores& v : report.views)
                if (v.reconstruction == r.name && v.learned.count(model.name))
                    values.push_back(v.learned.at(model.name));
            summarise(r.name, model.name, false, values);
        }
    }

    // The tables.
    const fs::path out(out_folder);
    const auto write = [&](const std::string& name, const std::string& text) {
        const std::string path = (out / name).string();
        writeFileAtomically(path, [&](std::ostream& o) { o << text; });
        report.written.push_back(path);
    };
    std::ostringstream csv;
    csv << "reconstruction,view,pixels,psnr_db,ssim,ms_ssim,flip";
    for (const auto& model : params.learned) csv << "," << model.name;
    csv << (params.shift_px ? ",shift_x_px,shift_y_px,shifted_psnr_db,shifted_ssim,shifted_flip" : "")
        << ",render,image\n";
    for (const ViewScores& v : report.views) {
        csv << v.reconstruction << "," << v.view << "," << v.pixels << "," << number(v.psnr_db) << ","
            << number(v.ssim) << "," << number(v.ms_ssim) << "," << number(v.flip);
        for (const auto& model : params.learned)
            csv << "," << number(v.learned.count(model.name) ? v.learned.at(model.name) : std::nan(""));
        if (params.shift_px)
            csv << "," << v.shift_x_px << "," << v.shift_y_px << "," << number(v.shifted_psnr_db) << ","
                << number(v.shifted_ssim) << "," << number(v.shifted_flip);
        csv << "," << v.render << "," << v.image << "\n";
    }
    write("per_view.csv", csv.str());
    std::ostringstream summary_csv, md;
    summary_csv << "reconstruction,metric,views,mean,sd,higher_is_better\n";
    for (const MetricSummary& s : report.summary)
        summary_csv << s.reconstruction << "," << s.metric << "," << s.views << "," << number(s.mean) << ","
                    << number(s.sd) << "," << (s.higher_is_better ? "TRUE" : "FALSE") << "\n";
    write("summary.csv", summary_csv.str());
    std::vector<std::string> shown;
    for (const MetricSummary& s : report.summary)
        if (std::find(shown.begin(), shown.end(), s.metric) == shown.end()) shown.push_back(s.metric);
    md << "| reconstruction | views |";
    for (const auto& m : shown) {
        const bool higher =
            std::find_if(report.summary.begin(), report.summary.end(), [&](const MetricSummary& s) {
                return s.metric == m;
            })->higher_is_better;
        md << " " << m << (higher ? " ↑" : " ↓") << " |";
    }
    md << "\n|---|---|";
    for (std::size_t k = 0; k < shown.size(); ++k) md << "---|";
    md << "\n";
    for (const ReconstructionRenders& r : reconstructions) {
        int views = 0;
        std::ostringstream cells;
        for (const auto& m : shown) {
            auto it = std::find_if(report.summary.begin(), report.summary.end(), [&](const MetricSummary& s) {
                return s.reconstruction == r.name && s.metric == m;
            });
            if (it == report.summary.end()) {
                cells << " – |";
                continue;
            }
            views = std::max(views, it->views);
            char text[64];
            std::snprintf(text, sizeof text,
                          m.find("psnr") != std::string::npos ? " %.2f ± %.2f |" : " %.4f ± %.4f |", it->mean,
                          std::isfinite(it->sd) ? it->sd : 0.0);
            cells << text;
        }
        md << "| " << r.name << " | " << views << " |" << cells.str() << "\n";
    }
    write("summary.md", md.str());
    nlohmann::json doc = {
        {"schema", "mrcompare.visual-consistency/1"},
        {"images", images_folder},
        {"problems", report.problems},
        {"pixels_per_degree", params.flip.pixels_per_degree},
        {"shift_px", params.shift_px},
        {"learned_metrics",
         params.learned.empty()
             ? nlohmann::json("none configured (LPIPS, DISTS: --lpips / --dists MODEL.onnx)")
             : nlohmann::json(nullptr)}};
    for (const MetricSummary& s : report.summary)
        doc["summary"].push_back(
            {{"reconstruction", s.reconstruction},
             {"metric", s.metric},
             {"views", s.views},
             {"mean", s.mean},
             {"sd", std::isfinite(s.sd) ? nlohmann::json(s.sd) : nlohmann::json(nullptr)},
             {"higher_is_better", s.higher_is_better}});
    for (const ViewScores& v : report.views) {
        nlohmann::json j = {
            {"reconstruction", v.reconstruction},
            {"view", v.view},
            {"pixels", v.pixels},
            {"psnr_db", std::isfinite(v.psnr_db) ? nlohmann::json(v.psnr_db) : nlohmann::json(nullptr)},
            {"ssim", v.ssim},
            {"ms_ssim", std::isfinite(v.ms_ssim) ? nlohmann::json(v.ms_ssim) : nlohmann::json(nullptr)},
            {"flip", v.flip},
            {"render", v.render},
            {"image", v.image},
            {"flip_map", v.flip_map},
            {"learned", v.learned}};
        if (params.shift_px)
            j["shifted"] = {{"dx_px", v.shift_x_px},
                            {"dy_px", v.shift_y_px},
                            {"psnr_db", v.shifted_psnr_db},
                            {"ssim", v.shifted_ssim},
                            {"flip", v.shifted_flip}};
        doc["views"].push_back(j);
    }
    write("summary.json", doc.dump(2));

    // The worst and best views by FLIP: image | render | FLIP map, a row each.
    std::vector<const ViewScores*> order;
    for (const ViewScores& v : report.views) order.push_back(&v);
    std::sort(order.begin(), order.end(),
              [](const ViewScores* a, const ViewScores* b) { return a->flip > b->flip; });
    std::vector<std::pair<const ViewScores*, std::string>> rows;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, order.size()); ++k)
        rows.emplace_back(order[k], "worst");
    for (std::size_t k = order.size() > 3 ? std::max<std::size_t>(3, order.size() - 3) : order.size();
         k < order.size(); ++k)
        rows.emplace_back(order[k], "best");
    constexpr int thumb_h = 200, label_h = 26;
    std::vector<cv::Mat> stacked;
    for (const auto& [v, kind] : rows) {
        std::vector<cv::Mat> cells;
        for (const std::string& file : {v->image, v->render, v->flip_map}) {
            cv::Mat m = file.empty() ? cv::Mat() : cv::imread(file, cv::IMREAD_COLOR);
            if (m.empty()) m = cv::Mat(thumb_h, thumb_h, CV_8UC3, cv::Scalar(220, 220, 220));
            cv::resize(m, m, cv::Size(std::max(1, m.cols * thumb_h / std::max(1, m.rows)), thumb_h), 0, 0,
                       cv::INTER_AREA);
            cells.push_back(m);
        }
        cv::Mat row;
        cv::hconcat(cells, row);
        cv::Mat labelled(row.rows + label_h, row.cols, CV_8UC3, cv::Scalar(255, 255, 255));
        row.copyTo(labelled(cv::Rect(0, label_h, row.cols, row.rows)));
        char text[160];
        std::snprintf(text, sizeof text, "%s: %s / %s   FLIP %.3f  PSNR %.2f dB  SSIM %.3f", kind.c_str(),
                      v->reconstruction.c_str(), v->view.c_str(), v->flip, v->psnr_db, v->ssim);
        plots::draw::text(labelled, text, {6, 18}, 0.45);
        stacked.push_back(labelled);
    }
    int width = 0;
    for (const auto& m : stacked) width = std::max(width, m.cols);
    for (auto& m : stacked)
        if (m.cols < width)
            cv::copyMakeBorder(m, m, 0, 0, 0, width - m.cols, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    cv::Mat header(label_h, width, CV_8UC3, cv::Scalar(255, 255, 255));
    plots::draw::text(header, "image  |  render  |  FLIP error (0 dark .. 1 yellow; grey: not covered)",
                      {6, 18}, 0.45);
    stacked.insert(stacked.begin(), header);
    cv::Mat grid;
    cv::vconcat(stacked, grid);
    const std::string grid_path = (out / "views.png").string();
    plots::draw::write(grid_path, grid);
    report.written.push_back(grid_path);
    return report;
}

}  // namespace mrc::eval
