// Our own Wavefront OBJ reader. assimp's OBJ importer keeps a copy of every face corner and then
// welds them, which costs several times the mesh's size for a 5 M-vertex photogrammetry mesh;
// this one streams the memory-mapped file once and builds each output vertex from its
// (position, uv, normal) index triple with a compact per-position chain, so peak memory stays
// under twice the loaded mesh (measured in tests/bench/bench_formats.cpp).
#include "mrc/io/mesh_formats.h"
#include "image_codec.h"
#include "mrc/util/error.h"
#include "mrc/util/mapped_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

namespace mrc::io {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

struct Cursor {
    const char* p;
    const char* end;
    void skipSpaces() {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    }
    bool atLineEnd() const { return p >= end || *p == '\n'; }
    void nextLine() {
        const void* newline = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        p = newline ? static_cast<const char*>(newline) + 1 : end;
    }
    bool number(float& value) {
        skipSpaces();
        if (p < end && *p == '+') ++p;
        auto [next, ec] = std::from_chars(p, end, value);
        if (ec == std::errc::result_out_of_range) {
            value = std::numeric_limits<float>::infinity();
            while (next < end && *next != ' ' && *next != '\t' && *next != '\n' && *next != '\r') ++next;
        } else if (ec != std::errc()) {
            return false;
        }
        p = next;
        return true;
    }
    std::string_view word() {
        skipSpaces();
        const char* start = p;
        while (p < end && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') ++p;
        return {start, static_cast<std::size_t>(p - start)};
    }
    std::string_view rest() {
        skipSpaces();
        const char* start = p;
        while (p < end && *p != '\n') ++p;
        const char* stop = p;
        while (stop > start && (stop[-1] == ' ' || stop[-1] == '\r' || stop[-1] == '\t')) --stop;
        return {start, static_cast<std::size_t>(stop - start)};
    }
};

// A face corner's reference "v", "v/vt", "v//vn" or "v/vt/vn" (1-based, or negative = relative).
bool parseIndex(std::string_view text, std::int64_t& value) {
    if (text.empty()) return false;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && ptr == text.data() + text.size() && value != 0;
}

std::uint32_t resolve(std::int64_t index, std::size_t count) {
    const std::int64_t zero_based = index > 0 ? index - 1 : static_cast<std::int64_t>(count) + index;
    return zero_based >= 0 && zero_based < static_cast<std::int64_t>(count) ? static_cast<std::uint32_t>(zero_based) : kNone;
}

Image loadImage(const std::filesystem::path& file) {
    return detail::toImage(cv::imread(file.string(), cv::IMREAD_UNCHANGED), file.string());
}

void readMtl(const std::filesystem::path& file, TriangleMesh& mesh, std::map<std::string, int>& by_name,
             ReadReport& report) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        report.warn(sentence("ReadWarning", "%1: material library not found; materials use the default grey").with(file.string()));
        return;
    }
    const MappedFile mtl(file.string());
    Cursor c{reinterpret_cast<const char*>(mtl.data()), reinterpret_cast<const char*>(mtl.data()) + mtl.size()};
    std::map<std::string, int> textures;
    Material* current = nullptr;
    while (c.p < c.end) {
        const std::string_view key = c.word();
        if (key == "newmtl") {
            const std::string name(c.rest());
            by_name[name] = static_cast<int>(mesh.materials.size());
            mesh.materials.push_back({name});
            current = &mesh.materials.back();
        } else if (current && key == "Kd") {
            float r = 0.8f, g = 0.8f, b = 0.8f;
            if (c.number(r) && c.number(g) && c.number(b)) current->diffuse_color = {r, g, b};
        } else if (current && (key == "d" || key == "Tr")) {
            float v = 1.0f;
            if (c.number(v)) current->opacity = key == "d" ? v : 1.0f - v;
        } else if (current && key == "map_Kd") {
            // The file name is the last word (options such as -s may precede it).
            std::string_view rest = c.rest();
            const std::size_t space = rest.find_last_of(" \t");
            std::string name(space == std::string_view::npos ? rest : rest.substr(space + 1));
            std::replace(name.begin(), name.end(), '\\', '/');
            auto it = textures.find(name);
            if (it == textures.end()) {
                Image image = loadImage(file.parent_path() / name);
                int index = -1;
                if (image.empty()) {
                    report.warn(sentence("ReadWarning", "%1: texture '%2' could not be read").with(file.string(), name));
                } else {
                    index = static_cast<int>(mesh.textures.size());
                    mesh.textures.push_back(std::move(image));
                }
                it = textures.emplace(name, index).first;
            }
            current->diffuse_texture = it->second;
        }
        c.nextLine();
    }
}

}  // namespace

TriangleMesh readObj(const std::string& path, ReadReport& report) {
    const MappedFile file(path);
    const char* begin = reinterpret_cast<const char*>(file.data());
    Cursor c{begin, begin + file.size()};
    FloatArray positions, uvs, normals;
    // One record per distinct (v, vt, vn) corner; head[v] starts the chain of records using v.
    struct Corner {
        std::uint32_t v, vt, vn, next;
    };
    LargeArray<Corner> corners;
    LargeArray<std::uint32_t> head;
    TriangleMesh mesh;
    std::map<std::string, int> material_names;
    std::int32_t material = -1;
    std::uint64_t line = 0;
    std::size_t bad_faces = 0, degenerate = 0;
    std::vector<std::uint32_t> polygon;
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();

    auto vertexFor = [&](std::uint32_t v, std::uint32_t vt, std::uint32_t vn) {
        if (head.size() <= v) head.resize(std::max<std::size_t>(v + 1, head.size() * 3 / 2 + 16), kNone);
        for (std::uint32_t r = head[v]; r != kNone; r = corners[r].next)
            if (corners[r].vt == vt && corners[r].vn == vn) return r;
        const auto index = static_cast<std::uint32_t>(corners.size());
        corners.push_back({v, vt, vn, head[v]});
        head[v] = index;
        return index;
    };
    auto fail = [&](const std::string& problem) { throw FileError(path, problem, FileLocation::atLine(line)); };

    // Count the lines of each kind first (a fast scan of the mapped file) so every array is
    // allocated once at its final size: growing by doubling would hold two copies at a time.
    {
        std::size_t v = 0, vt = 0, vn = 0, f = 0;
        for (const char* p = begin; p < c.end;) {
            while (p < c.end && (*p == ' ' || *p == '\t')) ++p;
            if (p + 1 < c.end && p[0] == 'v') {
                if (p[1] == ' ' || p[1] == '\t') ++v;
                else if (p[1] == 't') ++vt;
                else if (p[1] == 'n') ++vn;
            } else if (p + 1 < c.end && p[0] == 'f' && (p[1] == ' ' || p[1] == '\t')) {
                ++f;
            }
            const void* newline = std::memchr(p, '\n', static_cast<std::size_t>(c.end - p));
            p = newline ? static_cast<const char*>(newline) + 1 : c.end;
        }
        positions.reserve(3 * v);
        uvs.reserve(2 * vt);
        normals.reserve(3 * vn);
        corners.reserve(v);
        head.assign(v, kNone);
        mesh.faces.reserve(3 * f);  // polygons with more corners grow it, rarely
        mesh.face_materials.reserve(f);
    }
    while (c.p < c.end) {
        ++line;
        const std::string_view key = c.word();
        if (key == "v") {
            float x = 0.0f, y = 0.0f, z = 0.0f;  // fail() throws; clang cannot tell
            if (!c.number(x) || !c.number(y) || !c.number(z)) fail("a vertex needs three numbers");
            positions.insert(positions.end(), {x, y, z});
        } else if (key == "vt") {
            float u = 0.0f, v = 0.0f;
            if (!c.number(u)) fail("a texture coordinate needs a number");
            c.skipSpaces();
            if (!c.atLineEnd()) c.number(v);
            uvs.insert(uvs.end(), {u, v});
        } else if (key == "vn") {
            float x = 0.0f, y = 0.0f, z = 0.0f;
            if (!c.number(x) || !c.number(y) || !c.number(z)) fail("a normal needs three numbers");
            normals.insert(normals.end(), {x, y, z});
        } else if (key == "f") {
            polygon.clear();
            bool valid = true;
            while (true) {
                const std::string_view token = c.word();
                if (token.empty()) break;
                const std::size_t s1 = token.find('/');
                const std::size_t s2 = s1 == std::string_view::npos ? s1 : token.find('/', s1 + 1);
                std::int64_t vi = 0, ti = 0, ni = 0;
                if (!parseIndex(token.substr(0, s1), vi)) fail("bad vertex reference '" + std::string(token.substr(0, 40)) + "'");
                std::uint32_t v = resolve(vi, positions.size() / 3), vt = kNone, vn = kNone;
                if (s1 != std::string_view::npos) {
                    const std::string_view t = token.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
                    if (!t.empty() && (!parseIndex(t, ti) || (vt = resolve(ti, uvs.size() / 2)) == kNone)) valid = false;
                    if (s2 != std::string_view::npos &&
                        (!parseIndex(token.substr(s2 + 1), ni) || (vn = resolve(ni, normals.size() / 3)) == kNone))
                        valid = false;
                }
                if (v == kNone) valid = false;
                if (valid) polygon.push_back(vertexFor(v, vt, vn));
            }
            if (!valid || polygon.size() < 3) {
                ++bad_faces;
            } else {
                for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {  // fan triangulation
                    if (polygon[0] == polygon[k] || polygon[k] == polygon[k + 1] || polygon[0] == polygon[k + 1]) {
                        ++degenerate;
                        continue;
                    }
                    mesh.faces.insert(mesh.faces.end(), {polygon[0], polygon[k], polygon[k + 1]});
                    mesh.face_materials.push_back(material);
                }
            }
        } else if (key == "usemtl") {
            const std::string name(c.rest());
            auto it = material_names.find(name);
            if (it == material_names.end()) {
                it = material_names.emplace(name, static_cast<int>(mesh.materials.size())).first;
                mesh.materials.push_back({name});
            }
            material = it->second;
        } else if (key == "mtllib") {
            readMtl(folder / std::string(c.rest()), mesh, material_names, report);
        }
        c.nextLine();
    }
    if (mesh.faces.empty()) throw FileError(path, "the file holds no faces");
    if (bad_faces)
        report.warn(sentence("ReadWarning", "%1: skipped %2 faces with missing or out-of-range references").with(path, bad_faces));
    if (degenerate) report.warn(sentence("ReadWarning", "%1: skipped %2 degenerate triangles").with(path, degenerate));
    head = {};

    // Build the vertices. When each corner is (i, i, i) in order, the parsed arrays already are
    // the output: move them instead of copying.
    const std::size_t n = corners.size();
    const bool has_uv = std::any_of(corners.begin(), corners.end(), [](const Corner& k) { return k.vt != kNone; });
    const bool has_normals = std::all_of(corners.begin(), corners.end(), [](const Corner& k) { return k.vn != kNone; });
    bool identity = n * 3 == positions.size();
    for (std::size_t i = 0; i < n && identity; ++i)
        identity = corners[i].v == i && (!has_uv || corners[i].vt == i) && (!has_normals || corners[i].vn == i);
    if (identity && (!has_uv || uvs.size() == 2 * n) && (!has_normals || normals.size() == 3 * n)) {
        mesh.vertices = std::move(positions);
        if (has_uv) mesh.uvs = std::move(uvs);
        if (has_normals) mesh.normals = std::move(normals);
    } else {
        mesh.vertices.resize(3 * n);
        if (has_uv) mesh.uvs.resize(2 * n);
        if (has_normals) mesh.normals.resize(3 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const Corner& k = corners[i];
            std::memcpy(&mesh.vertices[3 * i], &positions[3 * static_cast<std::size_t>(k.v)], 12);
            if (has_uv && k.vt != kNone) std::memcpy(&mesh.uvs[2 * i], &uvs[2 * static_cast<std::size_t>(k.vt)], 8);
            if (has_normals) std::memcpy(&mesh.normals[3 * i], &normals[3 * static_cast<std::size_t>(k.vn)], 12);
        }
    }
    corners = {};
    if (!has_normals) mesh.computeVertexNormals();
    return mesh;
}

}  // namespace mrc::io
