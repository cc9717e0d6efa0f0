// Mesh primitives (glTF 2.0 §3.7.2): attributes POSITION, NORMAL, TEXCOORD_n and TANGENT into wrinkle::Vertex,
// topology into a triangle list, tangent frames as the file supplies them (w included) or as our builder
// makes them: MikkTSpace's (mikktspace.h, DESIGN.md "MikkTSpace is the contract for glTF") unless asked
// for the per-vertex average (tangent_frames.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/error.h"
#include "core/mikktspace.h"
#include "core/tangent_frames.h"
#include "io/gltf/convert.h"

namespace wrinkle::io::gltf {

namespace {

const char* modeName(int mode) {
    switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    default: return "unknown";
    }
}

// §3.7.2.1: strips and fans as triangle lists, winding kept (odd strip triangles swap their first two).
// A TRIANGLES list whose count is not a multiple of 3 draws its complete triangles, as a GPU would (the
// validator only warns: MESH_PRIMITIVE_INCOMPATIBLE_MODE).
std::vector<std::uint32_t> triangleList(int mode, std::vector<std::uint32_t> indices, const std::string& what,
                                        std::vector<std::string>& warnings) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0) {
            warnings.push_back(what + ": " + std::to_string(indices.size()) +
                               " vertices for TRIANGLES, not a multiple of 3; the last " +
                               std::to_string(indices.size() % 3) + " are ignored");
            indices.resize(indices.size() - indices.size() % 3);
        }
        return indices;
    }
    std::vector<std::uint32_t> list;
    if (indices.size() < 3) return list;
    list.reserve(3 * (indices.size() - 2));
    for (std::size_t i = 0; i + 2 < indices.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
            list.insert(list.end(), {indices[i + (i % 2)], indices[i + 1 - (i % 2)], indices[i + 2]});
        else // fan
            list.insert(list.end(), {indices[i + 1], indices[i + 2], indices[0]});
    }
    return list;
}

struct Attribute {
    int accessor = -1;
    std::vector<float> values;
};

Attribute readAttribute(const Source& source, const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                        const std::string& name, int components, std::size_t vertexCount, const std::string& what) {
    Attribute attribute;
    auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end()) return attribute;
    attribute.accessor = it->second;
    std::string use = name + " of " + what;
    AccessorData data = readAccessor(source, model, it->second, use);
    if (data.components != components)
        source.fail("accessor " + std::to_string(it->second) + " (" + use + ") has " +
                    std::to_string(data.components) + " components per element; " + name + " needs " +
                    std::to_string(components));
    if (vertexCount != 0 && data.count != vertexCount)
        source.fail(what + ": " + name + " has " + std::to_string(data.count) + " elements, POSITION has " +
                    std::to_string(vertexCount));
    attribute.values = accessorFloats(source, data, "accessor " + std::to_string(it->second) + " (" + use + ")");
    return attribute;
}

glm::vec3 faceNormal(const Mesh& mesh, std::size_t triangle) {
    const auto& v = mesh.vertices;
    const auto* i = &mesh.indices[3 * triangle];
    return glm::cross(v[i[1]].position - v[i[0]].position, v[i[2]].position - v[i[0]].position);
}

glm::vec3 unitOr(glm::vec3 v, glm::vec3 fallback) {
    float length = glm::length(v);
    return length > 1e-30f && std::isfinite(length) ? v / length : fallback;
}

// Angle-weighted vertex normals, with vertices at the same position welded for the sum (a uv seam must
// not crease a smooth surface).
std::vector<glm::vec3> smoothNormals(const Mesh& mesh) {
    struct Key {
        std::uint32_t bits[3];
        bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            return (std::size_t(k.bits[0]) * 73856093u) ^ (std::size_t(k.bits[1]) * 19349663u) ^
                   (std::size_t(k.bits[2]) * 83492791u);
        }
    };
    std::unordered_map<Key, std::uint32_t, Hash> welded;
    std::vector<std::uint32_t> group(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        Key key;
        std::memcpy(key.bits, &mesh.vertices[i].position, sizeof key.bits);
        group[i] = welded.emplace(key, std::uint32_t(welded.size())).first->second;
    }
    std::vector<glm::vec3> sums(welded.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::vec3 n = unitOr(faceNormal(mesh, t), glm::vec3(0.0f));
        for (int c = 0; c < 3; ++c) {
            const auto* i = &mesh.indices[3 * t];
            glm::vec3 a = mesh.vertices[i[(c + 1) % 3]].position - mesh.vertices[i[c]].position;
            glm::vec3 b = mesh.vertices[i[(c + 2) % 3]].position - mesh.vertices[i[c]].position;
            float angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
            sums[group[i[c]]] += n * angle;
        }
    }
    std::vector<glm::vec3> normals(mesh.vertices.size());
    for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = unitOr(sums[group[i]], glm::vec3(0, 0, 1));
    return normals;
}

// §3.7.2.1 "When normals are not specified, client implementations MUST calculate flat normals": every
// triangle gets its own three vertices.
void makeFlatNormals(Mesh& mesh) {
    std::vector<Vertex> vertices;
    vertices.reserve(mesh.indices.size());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::vec3 n = unitOr(faceNormal(mesh, t), glm::vec3(0, 0, 1));
        for (int c = 0; c < 3; ++c) {
            vertices.push_back(mesh.vertices[mesh.indices[3 * t + std::size_t(c)]]);
            vertices.back().normal = n;
        }
    }
    mesh.vertices = std::move(vertices);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = std::uint32_t(i);
}

// Supplied tangents are used as they are where each has a finite, non-zero xyz and w = +-1 (§3.7.2.1).
// Returns the vertices whose value is not usable; their tangent is left untouched here.
std::vector<std::size_t> applySuppliedTangents(Mesh& mesh, const std::vector<float>& t) {
    std::vector<std::size_t> bad;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::vec3 xyz(t[4 * i], t[4 * i + 1], t[4 * i + 2]);
        float w = t[4 * i + 3], length = glm::length(xyz);
        bool finite = std::isfinite(xyz.x) && std::isfinite(xyz.y) && std::isfinite(xyz.z) && std::isfinite(length);
        if (!finite || !(length > 1e-6f) || !(std::abs(std::abs(w) - 1.0f) <= 1e-3f)) bad.push_back(i);
        else mesh.vertices[i].tangent = glm::vec4(xyz / length, w < 0.0f ? -1.0f : 1.0f);
    }
    return bad;
}

// The loader's tangent builder on `mesh`; returns the vertices it appended. MikkTSpace leaves a zero tangent
// where a vertex's corners sum to nothing (a corner of zero angle), as the reference does; the shaders
// normalise T, so such a vertex gets a unit tangent perpendicular to N instead, its w kept (found by the
// glTF fuzzer: tests/fuzz/regressions/gltf).
std::size_t buildFrames(Mesh& mesh, TangentRule rule) {
    if (rule != TangentRule::MikkTSpace) return buildTangentFrames(mesh).splitVertices;
    const MikkTSpaceStats stats = buildMikkTSpaceFrames(mesh);
    if (stats.zeroTangents > 0)
        for (Vertex& v : mesh.vertices)
            if (!(glm::length(glm::vec3(v.tangent)) > 0.0f))
                v.tangent = glm::vec4(anyPerpendicular(v.normal), v.tangent.w < 0.0f ? -1.0f : 1.0f);
    return stats.splitVertices;
}

// The vertices in `bad` get the frame the loader's builder (MikkTSpace unless asked otherwise) makes for
// them; the file's other tangents stay. The builder runs on a copy (it may split vertices there, appending the
// copies): each repaired vertex takes its own index's frame.
void repairTangents(Mesh& mesh, const std::vector<std::size_t>& bad, TangentRule rule) {
    Mesh rebuilt = mesh;
    buildFrames(rebuilt, rule);
    for (std::size_t i : bad) mesh.vertices[i].tangent = rebuilt.vertices[i].tangent;
}

// Supplied TANGENT: kept where usable, repaired vertex by vertex where not; false when none was usable
// (then the caller rebuilds them all).
bool useSuppliedTangents(Mesh& mesh, const std::vector<float>& t, TangentRule rule, const std::string& what,
                         std::vector<std::string>& warnings) {
    std::vector<std::size_t> bad = applySuppliedTangents(mesh, t);
    if (bad.empty()) return true;
    std::string count = std::to_string(bad.size()) + " of " + std::to_string(mesh.vertices.size());
    if (bad.size() == mesh.vertices.size()) {
        warnings.push_back(what + ": " + count + " TANGENT values are zero-length, non-finite or have w other "
                           "than +-1; all its tangents are rebuilt");
        return false;
    }
    repairTangents(mesh, bad, rule);
    warnings.push_back(what + ": " + count + " TANGENT values are zero-length, non-finite or have w other than "
                       "+-1; those vertices' frames are rebuilt, the file's other tangents are kept");
    return true;
}

} // namespace

GltfPrimitive convertPrimitive(const Source& source, const tinygltf::Model& model, int meshIndex,
                               int primitiveIndex, int uvSet, int secondUvSet, const GltfLoadOptions& options,
                               std::vector<std::string>& warnings) {
    const std::string what = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitiveIndex);
    const tinygltf::Primitive& primitive =
        model.meshes[std::size_t(meshIndex)].primitives[std::size_t(primitiveIndex)];
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
        source.fail(what + ": mode " + std::to_string(mode) + " (" + modeName(mode) +
                    "): wrinkle draws triangles, strips and fans only");

    Attribute position = readAttribute(source, model, primitive, "POSITION", 3, 0, what);
    if (position.accessor < 0) source.fail(what + " has no POSITION attribute");
    const std::size_t vertexCount = position.values.size() / 3;
    if (vertexCount == 0) source.fail(what + ": POSITION has no elements");
    Attribute normal = readAttribute(source, model, primitive, "NORMAL", 3, vertexCount, what);
    std::string uvName = "TEXCOORD_" + std::to_string(uvSet);
    if (uvSet != 0 && !primitive.attributes.count(uvName)) {
        warnings.push_back(what + ": its material reads " + uvName + ", which it lacks; TEXCOORD_0 is used");
        uvName = "TEXCOORD_0", uvSet = 0;
    }
    Attribute uv = readAttribute(source, model, primitive, uvName, 2, vertexCount, what);
    Attribute tangent = readAttribute(source, model, primitive, "TANGENT", 4, vertexCount, what);
    if (secondUvSet == uvSet) secondUvSet = -1; // the first set fell back to the second's
    const std::vector<VertexExtras> fileExtras =
        readVertexExtras(source, model, primitive, secondUvSet, options.vertexColors, vertexCount, what, warnings);

    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        std::string use = "indices of " + what;
        AccessorData data = readAccessor(source, model, primitive.indices, use);
        indices = accessorIndices(source, data, vertexCount, "accessor " + std::to_string(primitive.indices) +
                                                                 " (" + use + ")");
    } else {
        indices.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) indices[i] = std::uint32_t(i);
    }

    auto mesh = std::make_shared<Mesh>();
    mesh->indices = triangleList(mode, std::move(indices), what, warnings);
    mesh->vertices.resize(vertexCount);
    mesh->hasUvs = uv.accessor >= 0;
    mesh->hasTangents = false;
    for (std::size_t i = 0; i < vertexCount; ++i) {
        Vertex& v = mesh->vertices[i];
        v.position = glm::vec3(position.values[3 * i], position.values[3 * i + 1], position.values[3 * i + 2]);
        if (normal.accessor >= 0)
            v.normal = glm::vec3(normal.values[3 * i], normal.values[3 * i + 1], normal.values[3 * i + 2]);
        if (mesh->hasUvs) v.uv = glm::vec2(uv.values[2 * i], uv.values[2 * i + 1]);
    }

    // Which file vertex each converted vertex is, for skins, morph targets and the extras (unwelding and
    // splitting below keep triangle and corner order, so a corner's new vertex comes from its old one).
    std::vector<std::uint32_t> sourceVertex;
    const bool deformable = isDeformable(primitive);
    const bool traced = deformable || !fileExtras.empty();
    if (traced) {
        sourceVertex.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) sourceVertex[i] = std::uint32_t(i);
    }
    if (normal.accessor < 0) {
        if (options.missingNormals == MissingNormals::Flat) {
            if (traced) sourceVertex = mesh->indices; // vertex i is corner i
            makeFlatNormals(*mesh);
        }
        else {
            std::vector<glm::vec3> normals = smoothNormals(*mesh);
            for (std::size_t i = 0; i < vertexCount; ++i) mesh->vertices[i].normal = normals[i];
        }
    } else {
        std::vector<glm::vec3> fallback; // for zero-length normals in the file, made only when needed
        for (std::size_t i = 0; i < vertexCount; ++i) {
            Vertex& v = mesh->vertices[i];
            // Scaled by its largest component first: the square of (1e30, 0, 0) overflows float, and
            // glm::normalize made it a zero normal (found by the glTF fuzzer).
            const float largest = std::max({std::abs(v.normal.x), std::abs(v.normal.y), std::abs(v.normal.z)});
            if (largest > 1e-20f) v.normal = glm::normalize(v.normal / largest);
            else {
                if (fallback.empty()) fallback = smoothNormals(*mesh);
                v.normal = fallback[i];
            }
        }
    }

    GltfPrimitive out;
    out.material = primitive.material;
    out.meshIndex = meshIndex;
    out.primitiveIndex = primitiveIndex;
    out.uvSet = uvSet;
    out.secondUvSet = secondUvSet;
    bool supplied = false;
    if (tangent.accessor >= 0 && !options.regenerateTangents) {
        if (normal.accessor < 0)
            warnings.push_back(what + ": TANGENT without NORMAL is ignored (glTF 3.7.2.1); tangents are rebuilt");
        else supplied = useSuppliedTangents(*mesh, tangent.values, options.tangentRule, what, warnings);
    }
    if (supplied) {
        mesh->hasTangents = true;
        out.tangents = TangentSource::Supplied;
    } else {
        const std::vector<std::uint32_t> before = traced ? mesh->indices : std::vector<std::uint32_t>{};
        const std::size_t unsplit = mesh->vertices.size();
        out.splitVertices = buildFrames(*mesh, options.tangentRule);
        out.tangents = mesh->hasUvs ? TangentSource::Generated : TangentSource::None;
        if (traced) {
            sourceVertex.resize(mesh->vertices.size());
            for (std::size_t c = 0; c < before.size(); ++c)
                if (mesh->indices[c] >= unsplit) sourceVertex[mesh->indices[c]] = sourceVertex[before[c]];
        }
    }
    if (deformable) {
        try {
            out.deformation = readDeformation(source, model, primitive, sourceVertex, vertexCount, what);
        } catch (const Error& e) { // the shape is still drawable: undeformed
            warnings.push_back(source.reasonOf(e) + "; drawn undeformed");
        }
    }
    if (!fileExtras.empty()) {
        mesh->extras.resize(mesh->vertices.size());
        for (std::size_t v = 0; v < mesh->extras.size(); ++v) mesh->extras[v] = fileExtras[sourceVertex[v]];
    }
    out.mesh = std::move(mesh);
    return out;
}

Mesh reversedWinding(const Mesh& mesh) {
    Mesh out = mesh;
    for (std::size_t t = 0; t < out.triangleCount(); ++t) std::swap(out.indices[3 * t + 1], out.indices[3 * t + 2]);
    return out;
}

} // namespace wrinkle::io::gltf
