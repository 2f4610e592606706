// mrcompare export RESULT.json --anchor NAME[:UUID] --out EXPORT.json: an existing result document
// anchored as the studio's Export anchors it, with the same side files (--unity, --matrix).
#include "../command.h"
#include "mrc/document/export_files.h"
#include "mrc/util/error.h"

#include <nlohmann/json.hpp>

namespace mrc::cli {

void addExportCommand(CLI::App& app, Context& context) {
    auto* command = app.add_subcommand("export", "Anchor a registration result for the headset (as the studio's Export does)");
    struct Arguments {
        std::string result, anchor, up = "+y", out;
        bool unity = false, matrix = false;
    };
    auto a = std::make_shared<Arguments>();
    command->add_option("result", a->result, "A registration result document (mrcompare register --out, or the studio's export)")->required();
    command->add_option("--anchor", a->anchor, "NAME for the scan's frame, NAME:UUID for a spatial anchor")->required();
    command->add_option("--up", a->up, "The anchor frame's up axis: +y, +z, -y, ...")->capture_default_str();
    command->add_option("--out", a->out, "The anchored document to write (NAME.registration.json)")->required();
    command->add_flag("--unity", a->unity, "Also NAME.unity.json (the transform in Unity's left-handed convention)");
    command->add_flag("--matrix", a->matrix, "Also NAME.matrix.txt (the 4x4 matrix)");
    command->callback([&context, a] {
        context.action = [&context, a] {
            nlohmann::json doc = document::readResultDocument(a->result);
            // A document written before anchoring was on the CLI lacks the Unity form: made from its transform.
            if (!doc.contains("unity")) doc["unity"] = document::unityTransformJson(transformFromJson(doc["transform"]));
            doc["handedness"] = "right";
            document::setAnchor(doc, document::anchorFromText(a->anchor, a->up));
            const auto files = document::writeExport(doc, a->out, {a->unity, a->matrix, nullptr});
            if (context.json) context.out << nlohmann::json({{"files", files}, {"anchor", doc["anchor"]}}).dump(2) << "\n";
            else
                for (const auto& f : files) context.out << "wrote " << f << "\n";
            return 0;
        };
    });
}

}  // namespace mrc::cli
