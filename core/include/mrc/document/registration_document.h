// What leaves the product after a registration: the result document anchored to a frame the
// headset knows (schema mrcompare.registration/1, docs/registration-result.md), the same transform
// in Unity's left-handed convention, a plain 4x4 text file, and reading any of them back. A layer
// above the algorithms: registration/ takes data and returns data; files are read and hashed here.
#pragma once

#include "mrc/io/world_import.h"
#include "mrc/registration/pipeline.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace mrc::document {

using registration::PipelineParams;
using registration::RegistrationResult;

// The frame the transform is anchored to: the scan's own frame, or a named spatial anchor (a Quest
// spatial anchor's UUID, for example) in which the scan was taken.
struct AnchorFrame {
    std::string kind = "scan_frame";  // "scan_frame" or "spatial_anchor"
    std::string name = "scan";
    std::string uuid;                 // optional; 8-4-4-4-12 hex when given
    // Of the frame the transform maps into: the world frame is +y up (docs/conventions.md); the
    // target file's own up axis is in the document's target.import.
    std::string up_axis = "+y";
};

// How a file came into the world frame (io::loadIntoWorld): units, up axis and why, and the
// import transform (file coordinates to world).
nlohmann::json importFacts(const io::ImportFrame& frame);

// Path, content hash, importer, kind and `import` (importFacts) of an input file, as the document
// records them: of a file just loaded, or of one an application holds (the studio's assets).
nlohmann::json fileFacts(const std::string& path, const io::LoadResult& loaded);
nlohmann::json fileFacts(const std::string& path, const std::string& format, AssetKind kind, const io::ImportFrame& frame);

// How to read a document's input file again as it was read for the registration: its recorded
// up axis, and its units where the file's importer takes a units option.
io::LoadOptions loadOptionsFromFacts(const std::string& path, const nlohmann::json& file_facts);

// Adds `file_frame_transform`: the result's transform between the two files' own coordinates,
// target_import⁻¹ · transform · source_import (what a tool that reads the files as they are, with
// no unit scaling or up turn, needs). Does nothing when the document lacks either file's import.
void addFileFrameTransform(nlohmann::json& document);

// The complete result document: toJson(result, params) plus `anchor`, `handedness` ("right"),
// `unity` (the transform in Unity's left-handed, z-flipped convention), `methods` and
// `parameter_values` (every parameter by name, enough to repeat the run), and the input files
// when given (objects from fileFacts; null leaves them out). Throws ParameterError on a malformed UUID.
nlohmann::json anchoredDocument(const RegistrationResult& result, const PipelineParams& params, const AnchorFrame& anchor,
                                const nlohmann::json& source_facts, const nlohmann::json& target_facts);

// Sets (or replaces) a document's `anchor`; throws ParameterError on a malformed UUID, an unknown
// kind or an up axis other than ±x, ±y, ±z.
void setAnchor(nlohmann::json& document, const AnchorFrame& anchor);
// NAME or NAME:UUID as the command line gives it: the scan's frame named NAME, or the spatial
// anchor NAME with that UUID.
AnchorFrame anchorFromText(const std::string& text, const std::string& up_axis = "+y");

// Unity is left-handed with +y up and +z forward: the right-handed transform conjugated by the z
// mirror S = diag(1, 1, -1): M' = S M S. Gives schema, handedness "left", matrix_row_major,
// quaternion_xyzw (Unity's order), position_m and scale; readTransformFile mirrors it back.
nlohmann::json unityTransformJson(const Transform& transform);

// "r00 r01 r02 r03\n..." four rows, full precision, with a comment line saying what it maps.
std::string matrixText(const Transform& transform, const std::string& comment = "");

// Reads a transform from a result document (its `transform`), a bare transform object (a Unity
// one, handedness "left", mirrored back into the right-handed world), or a 4x4 text matrix, so
// that every file an export writes places the model where the export had it. Throws FileError
// naming the file and line.
Transform readTransformFile(const std::string& path);

// A result document file, parsed; throws FileError naming the file when it is not JSON, or is JSON
// of another kind (a ground truth, an export's Unity sidecar) without a `transform`.
nlohmann::json readResultDocument(const std::string& path);

// A result document read back (what toJson / anchoredDocument wrote): the result without the
// per-correspondence data, and the parameters from `methods` and `parameter_values` (the preset's
// defaults where a document has none). Throws ParameterError naming the field that is wrong.
RegistrationResult resultFromDocument(const nlohmann::json& document);
PipelineParams paramsFromDocument(const nlohmann::json& document);

// The anchor of a result document (defaults where the document has none).
AnchorFrame anchorFromDocument(const nlohmann::json& document);

}  // namespace mrc::document
