#include "mrc/sim/procedural_scene.h"

#include "mrc/util/error.h"
#include "mrc/util/random.h"

#include <Eigen/Geometry>

namespace mrc::sim {

namespace {

struct SceneRecipe {
    const char* name;
    double width_m, depth_m, height_m;  // x, z, y
    int tables, shelves, chairs, clutter;
};

constexpr SceneRecipe kRecipes[] = {
    {"closet", 3.0, 3.0, 2.4, 0, 2, 1, 6},   {"bedroom", 3.5, 3.2, 2.5, 1, 1, 1, 8},
    {"office", 4.0, 3.5, 2.6, 2, 2, 2, 10},  {"kitchen", 4.5, 3.5, 2.5, 1, 3, 2, 14},
    {"studio", 5.0, 4.0, 2.7, 2, 2, 3, 12},  {"lab", 5.5, 4.5, 2.8, 3, 3, 3, 16},
    {"lounge", 6.0, 5.0, 2.8, 2, 1, 5, 12},  {"hall", 7.0, 5.0, 3.0, 3, 4, 6, 20},
};

class MeshBuilder {
public:
    explicit MeshBuilder(TriangleMesh& mesh) : mesh_(mesh) {}
    // A quad o, o+u, o+u+v, o+v.
    void quad(const Eigen::Vector3f& o, const Eigen::Vector3f& u, const Eigen::Vector3f& v, int material) {
        const auto base = static_cast<std::uint32_t>(mesh_.vertexCount());
        for (const Eigen::Vector3f& p : {o, Eigen::Vector3f(o + u), Eigen::Vector3f(o + u + v), Eigen::Vector3f(o + v)})
            mesh_.vertices.insert(mesh_.vertices.end(), {p.x(), p.y(), p.z()});
        mesh_.faces.insert(mesh_.faces.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        mesh_.face_materials.insert(mesh_.face_materials.end(), {material, material});
    }
    // An axis-aligned box (all six sides).
    void box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, int material) {
        const Eigen::Vector3f d = hi - lo, x(d.x(), 0, 0), y(0, d.y(), 0), z(0, 0, d.z());
        quad(lo, z, x, material);          // bottom
        quad(lo + y, x, z, material);      // top
        quad(lo, x, y, material);          // front
        quad(lo + z, y, x, material);      // back
        quad(lo, y, z, material);          // left
        quad(lo + x, z, y, material);      // right
    }

private:
    TriangleMesh& mesh_;
};

int addMaterial(TriangleMesh& mesh, const char* name, float r, float g, float b) {
    Material m;
    m.name = name;
    m.diffuse_color = {r, g, b};
    mesh.materials.push_back(m);
    return static_cast<int>(mesh.materials.size()) - 1;
}

}  // namespace

std::vector<std::string> sceneNames() {
    std::vector<std::string> names;
    for (const auto& r : kRecipes) names.emplace_back(r.name);
    return names;
}

TriangleMesh proceduralScene(const std::string& name, std::uint64_t seed) {
    const SceneRecipe* recipe = nullptr;
    for (const auto& r : kRecipes)
        if (name == r.name) recipe = &r;
    if (!recipe) {
        std::string names;
        for (const auto& n : sceneNames()) names += (names.empty() ? "" : ", ") + n;
        throw ParameterError("unknown scene '" + name + "' (" + names + ")");
    }
    TriangleMesh mesh;
    MeshBuilder b(mesh);
    const int wall = addMaterial(mesh, "wall", 0.8f, 0.78f, 0.72f), floor = addMaterial(mesh, "floor", 0.55f, 0.42f, 0.3f),
              ceiling = addMaterial(mesh, "ceiling", 0.92f, 0.92f, 0.9f), wood = addMaterial(mesh, "wood", 0.6f, 0.45f, 0.35f),
              metal = addMaterial(mesh, "metal", 0.4f, 0.42f, 0.45f), fabric = addMaterial(mesh, "fabric", 0.2f, 0.35f, 0.6f),
              door = addMaterial(mesh, "door", 0.45f, 0.3f, 0.2f), clutter = addMaterial(mesh, "clutter", 0.85f, 0.25f, 0.2f);
    const float w = static_cast<float>(recipe->width_m), d = static_cast<float>(recipe->depth_m), h = static_cast<float>(recipe->height_m);
    const Eigen::Vector3f X(w, 0, 0), Y(0, h, 0), Z(0, 0, d);
    b.quad({0, 0, 0}, Z, X, floor);
    b.quad({0, h, 0}, X, Z, ceiling);
    b.quad({0, 0, 0}, X, Y, wall);
    b.quad({0, 0, d}, Y, X, wall);
    b.quad({0, 0, 0}, Y, Z, wall);
    b.quad({w, 0, 0}, Z, Y, wall);
    // A door set 2 cm into the wall x = w, and a window frame on the wall z = 0.
    b.box({w - 0.05f, 0.0f, 0.4f}, {w - 0.01f, 2.05f, 1.3f}, door);
    b.box({0.8f, 1.0f, 0.0f}, {1.9f, 1.05f, 0.08f}, wood);

    Random random(seed * 7919 + static_cast<std::uint64_t>(recipe - kRecipes));
    auto place = [&](float sx, float sz) {  // a free spot inside the room, away from the walls
        return Eigen::Vector2f(static_cast<float>(random.uniform(0.15, w - sx - 0.15)),
                               static_cast<float>(random.uniform(0.15, d - sz - 0.15)));
    };
    for (int i = 0; i < recipe->tables; ++i) {  // a top on four thin legs
        const Eigen::Vector2f at = place(1.2f, 0.7f);
        b.box({at.x(), 0.72f, at.y()}, {at.x() + 1.2f, 0.76f, at.y() + 0.7f}, wood);
        for (float lx : {0.02f, 1.14f})
            for (float lz : {0.02f, 0.64f}) b.box({at.x() + lx, 0, at.y() + lz}, {at.x() + lx + 0.04f, 0.72f, at.y() + lz + 0.04f}, metal);
    }
    for (int i = 0; i < recipe->shelves; ++i) {  // against the wall x = 0, with boards
        const float z0 = static_cast<float>(random.uniform(0.1, std::max(0.2, d - 1.1)));
        const float height = static_cast<float>(random.uniform(1.2, std::min(2.2, h - 0.2)));
        b.box({0.02f, 0, z0}, {0.42f, 0.02f, z0 + 1.0f}, wood);
        b.box({0.02f, 0, z0}, {0.42f, height, z0 + 0.02f}, wood);
        b.box({0.02f, 0, z0 + 0.98f}, {0.42f, height, z0 + 1.0f}, wood);
        for (float y = 0.4f; y < height; y += 0.4f) b.box({0.02f, y, z0}, {0.42f, y + 0.02f, z0 + 1.0f}, wood);
    }
    for (int i = 0; i < recipe->chairs; ++i) {  // seat, back and thin legs
        const Eigen::Vector2f at = place(0.45f, 0.45f);
        b.box({at.x(), 0.44f, at.y()}, {at.x() + 0.45f, 0.48f, at.y() + 0.45f}, fabric);
        b.box({at.x(), 0.48f, at.y() + 0.41f}, {at.x() + 0.45f, 0.95f, at.y() + 0.45f}, fabric);
        for (float lx : {0.0f, 0.42f})
            for (float lz : {0.0f, 0.42f}) b.box({at.x() + lx, 0, at.y() + lz}, {at.x() + lx + 0.03f, 0.44f, at.y() + lz + 0.03f}, metal);
    }
    for (int i = 0; i < recipe->clutter; ++i) {  // boxes and thin poles of many sizes
        const float size = static_cast<float>(random.uniform(0.08, 0.4));
        const Eigen::Vector2f at = place(size, size);
        const bool pole = random.uniform() < 0.3;
        const float height = pole ? static_cast<float>(random.uniform(0.8, 1.8)) : size * static_cast<float>(random.uniform(0.5, 1.5));
        const float width = pole ? 0.03f : size;
        b.box({at.x(), 0, at.y()}, {at.x() + width, height, at.y() + width}, clutter);
    }
    mesh.computeVertexNormals();
    mesh.validate();
    return mesh;
}

}  // namespace mrc::sim
