#include "mrc/io/load.h"
#include "mrc/io/mesh_formats.h"
#include "mrc/util/error.h"
#include "image_codec.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <map>

namespace mrc::io {

namespace {

using detail::toImage;

// Loads a material's diffuse (or glTF base colour) texture; -1 when it has none or it fails.
int loadTexture(const aiScene& scene, const aiMaterial& material, const std::filesystem::path& folder, TriangleMesh& mesh,
                std::map<std::string, int>& loaded, const std::string& path, ReadReport& report) {
    aiString name;
    if (material.GetTexture(aiTextureType_DIFFUSE, 0, &name) != AI_SUCCESS &&
        material.GetTexture(aiTextureType_BASE_COLOR, 0, &name) != AI_SUCCESS)
        return -1;
    const std::string key = name.C_Str();
    if (auto it = loaded.find(key); it != loaded.end()) return it->second;
    Image image;
    if (const aiTexture* embedded = scene.GetEmbeddedTexture(name.C_Str())) {
        if (embedded->mHeight == 0) {  // compressed (PNG, JPEG) bytes
            const cv::Mat bytes(1, static_cast<int>(embedded->mWidth), CV_8U, embedded->pcData);
            image = toImage(cv::imdecode(bytes, cv::IMREAD_UNCHANGED), "embedded:" + key);
        } else {  // raw BGRA texels
            const cv::Mat texels(static_cast<int>(embedded->mHeight), static_cast<int>(embedded->mWidth), CV_8UC4,
                                 embedded->pcData);
            image = toImage(texels, "embedded:" + key);
        }
    } else {
        std::string relative = key;
        std::replace(relative.begin(), relative.end(), '\\', '/');
        const std::filesystem::path file = folder / relative;
        image = toImage(cv::imread(file.string(), cv::IMREAD_UNCHANGED), file.string());
    }
    int index = -1;
    if (image.empty()) {
        report.warn(sentence("ReadWarning", "%1: texture '%2' could not be read; the material is shown untextured").with(path, key));
    } else {
        index = static_cast<int>(mesh.textures.size());
        mesh.textures.push_back(std::move(image));
    }
    loaded[key] = index;
    return index;
}

std::optional<LengthUnit> unitFromScale(double metres_per_unit) {
    for (LengthUnit unit : {LengthUnit::Metres, LengthUnit::Centimetres, LengthUnit::Millimetres, LengthUnit::Inches,
                            LengthUnit::Feet})
        if (std::abs(metresPerUnit(unit) - metres_per_unit) < 1e-6 * metres_per_unit) return unit;
    return std::nullopt;
}

}  // namespace

bool meshExtensionSupported(const std::string& extension) {
    static const char* kExtensions[] = {"obj", "gltf", "glb", "fbx", "ply", "dae", "stl", "3ds", "off"};
    return std::find_if(std::begin(kExtensions), std::end(kExtensions),
                        [&](const char* e) { return extension == e; }) != std::end(kExtensions);
}

TriangleMesh readMesh(const std::string& path, ReadReport& report, MeshFileFacts* facts) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw FileError(path, "no such file");
    if (extensionOf(path) == "obj") {
        if (facts) facts->source_format = "obj";
        return readObj(path, report);
    }
    Assimp::Importer importer;
    // Points and lines are not surfaces: let assimp drop them.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                           aiProcess_SortByPType | aiProcess_ValidateDataStructure | aiProcess_FindInvalidData;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
        throw FileError(path, std::string("cannot read mesh: ") + importer.GetErrorString());

    TriangleMesh mesh;
    std::size_t vertices = 0, faces = 0;
    bool normals = true, uvs = false, colours = false;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* part = scene->mMeshes[m];
        vertices += part->mNumVertices;
        faces += part->mNumFaces;
        normals = normals && part->HasNormals();
        uvs = uvs || part->HasTextureCoords(0);
        colours = colours || part->HasVertexColors(0);
    }
    if (faces == 0) throw FileError(path, "the file holds no triangles");
    mesh.vertices.reserve(3 * vertices);
    mesh.faces.reserve(3 * faces);
    mesh.face_materials.reserve(faces);
    if (normals) mesh.normals.reserve(3 * vertices);
    if (uvs) mesh.uvs.reserve(2 * vertices);
    if (colours) mesh.colors.reserve(3 * vertices);

    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::map<std::string, int> loaded_textures;
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
        const aiMaterial& source = *scene->mMaterials[i];
        Material material;
        aiString name;
        if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();
        aiColor4D colour;
        if (source.Get(AI_MATKEY_BASE_COLOR, colour) == AI_SUCCESS || source.Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS)
            material.diffuse_color = Eigen::Vector3f(colour.r, colour.g, colour.b);
        float opacity = 1.0f;
        if (source.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) material.opacity = opacity;
        material.diffuse_texture = loadTexture(*scene, source, folder, mesh, loaded_textures, path, report);
        mesh.materials.push_back(std::move(material));
    }

    std::size_t skipped_faces = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* part = scene->mMeshes[m];
        const auto base = static_cast<std::uint32_t>(mesh.vertexCount());
        for (unsigned v = 0; v < part->mNumVertices; ++v) {
            const aiVector3D& p = part->mVertices[v];
            mesh.vertices.insert(mesh.vertices.end(), {p.x, p.y, p.z});
            if (normals) {
                const aiVector3D& n = part->mNormals[v];
                mesh.normals.insert(mesh.normals.end(), {n.x, n.y, n.z});
            }
            if (uvs) {
                const aiVector3D t = part->HasTextureCoords(0) ? part->mTextureCoords[0][v] : aiVector3D(0, 0, 0);
                mesh.uvs.insert(mesh.uvs.end(), {t.x, t.y});
            }
            if (colours) {
                const aiColor4D c = part->HasVertexColors(0) ? part->mColors[0][v] : aiColor4D(1, 1, 1, 1);
                for (float channel : {c.r, c.g, c.b})
                    mesh.colors.push_back(static_cast<std::uint8_t>(std::clamp(channel, 0.0f, 1.0f) * 255.0f + 0.5f));
            }
        }
        for (unsigned f = 0; f < part->mNumFaces; ++f) {
            const aiFace& face = part->mFaces[f];
            if (face.mNumIndices != 3) {
                ++skipped_faces;
                continue;
            }
            for (unsigned k = 0; k < 3; ++k) mesh.faces.push_back(base + face.mIndices[k]);
            mesh.face_materials.push_back(part->mMaterialIndex < mesh.materials.size()
                                              ? static_cast<std::int32_t>(part->mMaterialIndex)
                                              : -1);
        }
    }
    if (skipped_faces) report.warn(sentence("ReadWarning", "%1: skipped %2 faces that are not triangles").with(path, skipped_faces));
    if (!normals) mesh.computeVertexNormals();
    // Drop vertices with NaN coordinates by collapsing the faces that use them.
    std::size_t bad_faces = 0;
    LargeArray<std::uint32_t> good_faces;
    LargeArray<std::int32_t> good_materials;
    good_faces.reserve(mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        bool finite = true;
        for (int k = 0; k < 3; ++k) finite = finite && mesh.vertex(mesh.faces[3 * f + k]).allFinite();
        if (!finite) {
            ++bad_faces;
            continue;
        }
        good_faces.insert(good_faces.end(), mesh.faces.begin() + 3 * f, mesh.faces.begin() + 3 * f + 3);
        good_materials.push_back(mesh.face_materials[f]);
    }
    if (bad_faces) {
        mesh.faces = std::move(good_faces);
        mesh.face_materials = std::move(good_materials);
        report.warn(sentence("ReadWarning", "%1: dropped %2 faces with NaN or infinite vertices").with(path, bad_faces));
    }

    if (facts) {
        const std::string extension = extensionOf(path);
        facts->source_format = extension;
        if (extension == "gltf" || extension == "glb") {
            facts->stated_units = LengthUnit::Metres;  // the glTF specification's unit
            facts->up_axis = "+y";  // the specification's; habitat and Matterport scenes are z-up in glTF all the same
            facts->up_axis_by_format = true;
        }
        if (scene->mMetaData) {
            double scale = 0.0;
            float scale_f = 0.0f;
            if (scene->mMetaData->Get("UnitScaleFactor", scale) || (scene->mMetaData->Get("UnitScaleFactor", scale_f) && (scale = scale_f)))
                if (scale > 0) facts->stated_units = unitFromScale(scale / 100.0);  // FBX: centimetres per unit
            int up = -1;
            if (scene->mMetaData->Get("UpAxis", up) && up >= 0 && up <= 2) {
                int sign = 1;
                scene->mMetaData->Get("UpAxisSign", sign);
                facts->up_axis = std::string(sign < 0 ? "-" : "+") + "xyz"[up];
                facts->up_axis_by_format = false;
            }
        }
    }
    return mesh;
}

}  // namespace mrc::io
