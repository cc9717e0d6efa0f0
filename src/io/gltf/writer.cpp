// `wrinkle tangents` behind the command line: a glTF model written back through tinygltf with each drawn
// primitive rebuilt from our Mesh (glTF 2.0 §3.7.2.1 attributes, TANGENT vec4 with w = +-1; §3.6 one
// buffer; §4.4 GLB's single BIN chunk; §3.8 images stored in buffer views).
#include "io/gltf/writer.h"

#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <system_error>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/gltf/convert.h"
#include "io/gltf/document.h"
#include "io/jpeg_codec.h"
#include "io/png_codec.h"

namespace wrinkle::io {

namespace {

namespace fs = std::filesystem;
using gltf::Source;

bool samePath(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// Everything that goes into the output's one buffer: views 4-byte aligned (§3.6.2.4: every accessor
// offset a multiple of its component size, and 4 covers all of them).
class BufferAppender {
  public:
    explicit BufferAppender(tinygltf::Model& model) : model_(model) {}

    int view(const void* data, std::size_t bytes, int target) {
        std::vector<unsigned char>& buffer = model_.buffers[0].data;
        while (buffer.size() % 4 != 0) buffer.push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buffer.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), p, p + bytes);
        model_.bufferViews.push_back(view);
        return int(model_.bufferViews.size() - 1);
    }

    // A float VECn accessor over `values` (count * components floats); min/max when asked (POSITION needs them).
    int floats(const std::vector<float>& values, int components, bool bounds = false) {
        tinygltf::Accessor a;
        a.bufferView = view(values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = values.size() / std::size_t(components);
        a.type = components == 2 ? TINYGLTF_TYPE_VEC2 : components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
        if (bounds) {
            a.minValues.assign(std::size_t(components), std::numeric_limits<double>::infinity());
            a.maxValues.assign(std::size_t(components), -std::numeric_limits<double>::infinity());
            for (std::size_t i = 0; i < values.size(); ++i) {
                const std::size_t c = i % std::size_t(components);
                a.minValues[c] = std::min(a.minValues[c], double(values[i]));
                a.maxValues[c] = std::max(a.maxValues[c], double(values[i]));
            }
        }
        return push(std::move(a));
    }

    int indices(const std::vector<std::uint32_t>& values) {
        tinygltf::Accessor a;
        a.bufferView = view(values.data(), values.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        a.count = values.size();
        a.type = TINYGLTF_TYPE_SCALAR;
        return push(std::move(a));
    }

  private:
    int push(tinygltf::Accessor a) {
        model_.accessors.push_back(std::move(a));
        return int(model_.accessors.size() - 1);
    }
    tinygltf::Model& model_;
};

// All buffers into buffer 0, views rebased: a GLB holds one BIN chunk, and one buffer is what the
// appender writes to. Each old buffer starts 8-aligned so its views keep their alignment.
void mergeBuffers(const Source& source, tinygltf::Model& model) {
    std::vector<unsigned char> merged;
    std::vector<std::size_t> base(model.buffers.size());
    for (std::size_t i = 0; i < model.buffers.size(); ++i) {
        while (merged.size() % 8 != 0) merged.push_back(0);
        base[i] = merged.size();
        merged.insert(merged.end(), model.buffers[i].data.begin(), model.buffers[i].data.end());
    }
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model.bufferViews[v];
        if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
            source.fail("buffer view " + std::to_string(v) + " names buffer " + std::to_string(view.buffer) +
                        ", which does not exist");
        view.byteOffset += base[std::size_t(view.buffer)];
        view.buffer = 0;
    }
    model.buffers.assign(1, tinygltf::Buffer{});
    model.buffers[0].data = std::move(merged);
}

// Images referenced by uri (external files or data URIs) move into buffer views: the output then does
// not depend on files beside the input.
void embedImages(tinygltf::Model& model, BufferAppender& appender, std::vector<std::string>& warnings) {
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        tinygltf::Image& image = model.images[i];
        // A data URI's bytes are in image.image with an empty uri (tinygltf keeps the uri of files only): such
        // an image was skipped here and written with neither uri nor buffer view (found by the tangents fuzzer).
        if (image.bufferView >= 0 || (image.uri.empty() && image.image.empty())) continue;
        const std::vector<unsigned char>& bytes = image.image;
        const bool png = png::hasPngSignature(bytes.data(), bytes.size());
        const bool jpeg = jpeg::hasSignature(bytes.data(), bytes.size());
        if (!png && !jpeg && !image.uri.empty()) {
            warnings.push_back("image " + std::to_string(i) + " (" + image.uri.substr(0, 64) +
                               ") is neither PNG nor JPEG data: its uri is kept as it is");
            continue;
        }
        if (!png && !jpeg) // a data URI has no uri to keep: its bytes go into the buffer as they are
            warnings.push_back("image " + std::to_string(i) + " (a data URI) is neither PNG nor JPEG data: its "
                               "bytes are kept as they are");
        image.bufferView = appender.view(bytes.data(), bytes.size(), 0);
        if (png || jpeg) image.mimeType = png ? "image/png" : "image/jpeg";
        else if (image.mimeType.empty()) image.mimeType = "application/octet-stream";
        image.uri.clear();
    }
}

// The rebuilt primitive reads its uv as TEXCOORD_0: its material's texture infos follow.
void useTexCoord0(tinygltf::Material& m) {
    m.pbrMetallicRoughness.baseColorTexture.texCoord = 0;
    m.pbrMetallicRoughness.metallicRoughnessTexture.texCoord = 0;
    m.normalTexture.texCoord = 0;
    m.occlusionTexture.texCoord = 0;
    m.emissiveTexture.texCoord = 0;
}

void rewritePrimitive(const GltfPrimitive& p, tinygltf::Model& model, BufferAppender& appender,
                      TangentRewriteReport& report) {
    const std::string what = "mesh " + std::to_string(p.meshIndex) + " primitive " + std::to_string(p.primitiveIndex);
    tinygltf::Primitive& primitive = model.meshes[std::size_t(p.meshIndex)].primitives[std::size_t(p.primitiveIndex)];
    report.verticesBefore += model.accessors[std::size_t(primitive.attributes.at("POSITION"))].count;
    const Mesh& mesh = *p.mesh;
    std::vector<float> positions, normals, uvs, tangents;
    for (const Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        uvs.insert(uvs.end(), {v.uv.x, v.uv.y});
        tangents.insert(tangents.end(), {v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w});
    }
    const std::string uvName = "TEXCOORD_" + std::to_string(p.uvSet);
    std::string dropped;
    for (const auto& [name, accessor] : primitive.attributes)
        if (name != "POSITION" && name != "NORMAL" && name != "TANGENT" && (name != uvName || !mesh.hasUvs))
            dropped += (dropped.empty() ? "" : ", ") + name;
    if (!dropped.empty()) report.warnings.push_back(what + ": dropped " + dropped + " (not carried by the rebuilt vertices)");
    if (!primitive.targets.empty()) {
        report.warnings.push_back(what + ": dropped its " + std::to_string(primitive.targets.size()) +
                                  " morph targets (their vertex counts no longer match)");
        primitive.targets.clear();
    }
    if (p.uvSet != 0 && mesh.hasUvs && primitive.material >= 0) {
        report.warnings.push_back(what + ": " + uvName + " written as TEXCOORD_0; material " +
                                  std::to_string(primitive.material) + " now reads TEXCOORD_0");
        useTexCoord0(model.materials[std::size_t(primitive.material)]);
    }

    primitive.attributes.clear();
    primitive.attributes["POSITION"] = appender.floats(positions, 3, true);
    primitive.attributes["NORMAL"] = appender.floats(normals, 3);
    if (mesh.hasUvs) {
        primitive.attributes["TEXCOORD_0"] = appender.floats(uvs, 2);
        primitive.attributes["TANGENT"] = appender.floats(tangents, 4);
    } else {
        ++report.withoutUvs;
    }
    primitive.indices = appender.indices(mesh.indices);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    ++report.primitives;
    report.verticesAfter += mesh.vertices.size();
    report.splitVertices += p.splitVertices;
}

// Morph weights of meshes whose primitives lost their targets (on the mesh and on the nodes using it).
void dropOrphanWeights(tinygltf::Model& model) {
    std::set<int> noTargets;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        bool any = false;
        for (const auto& primitive : model.meshes[m].primitives) any = any || !primitive.targets.empty();
        if (!any) {
            model.meshes[m].weights.clear();
            noTargets.insert(int(m));
        }
    }
    for (auto& node : model.nodes)
        if (noTargets.count(node.mesh)) node.weights.clear();
}

// tinygltf writes an object without properties as null ("nodes": [null]: an empty node, a grouping node with no
// name), which no reader takes back, tinygltf included. Such a node, texture or scene gets an empty extras
// object, which keeps it {} (found by the tangents fuzzer).
void keepEmptyObjects(const Source& input, tinygltf::Model& model) {
    const tinygltf::Value empty{tinygltf::Value::Object{}};
    auto bare = [](const auto& object) {
        return object.name.empty() && object.extensions.empty() && object.extras.Type() == tinygltf::NULL_TYPE;
    };
    for (auto& n : model.nodes)
        if (bare(n) && n.camera < 0 && n.mesh < 0 && n.skin < 0 && n.children.empty() && n.matrix.empty() &&
            n.rotation.empty() && n.scale.empty() && n.translation.empty() && n.weights.empty())
            n.extras = empty;
    for (auto& t : model.textures)
        if (bare(t) && t.source < 0 && t.sampler < 0) t.extras = empty;
    for (auto& scene : model.scenes)
        if (bare(scene) && scene.nodes.empty()) scene.extras = empty;
    // A skin without joints (glTF asks for one at least) tinygltf writes without its "joints", and then
    // refuses to read: such a file is refused here, before anything is written.
    for (std::size_t i = 0; i < model.skins.size(); ++i)
        if (model.skins[i].joints.empty())
            input.fail("skin " + std::to_string(i) + " has no joints (glTF requires one at least): it cannot be "
                       "written back");
}

void writeAtomically(const Source& out, const tinygltf::Model& model, bool binary) {
    TemporaryFile temporary(out.path);
    {
        std::ofstream stream(temporary.path(), std::ios::binary | std::ios::trunc);
        if (!stream) out.fail("cannot create the temporary file " + temporary.path().string());
        tinygltf::TinyGLTF writer;
        bool ok = writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, binary);
        stream.flush();
        if (!ok || !stream) out.fail("writing failed (disk full?)");
    }
    temporary.commit();
}

} // namespace

TangentRewriteReport writeGltfWithTangents(const fs::path& input, const fs::path& output) {
    const Source out{output, {}};
    std::string extension = output.extension().string();
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".glb" && extension != ".gltf") out.fail("the output must end in .glb or .gltf");
    if (samePath(input, output)) out.fail("is the input file; refusing to overwrite it");

    TangentRewriteReport report;
    GltfLoadOptions options;
    options.regenerateTangents = true;
    options.decodeTextures = false;
    options.exactNonRigidNodes = false; // the file's own primitives, in their own space, are written back
    Source source{input, options.limits};
    std::vector<std::string> warnings;
    tinygltf::Model model = gltf::readDocument(source, warnings);
    const GltfScene scene = gltf::sceneFromDocument(source, model, options, std::move(warnings)); // checks what is drawn
    report.warnings = scene.warnings;

    mergeBuffers(source, model);
    BufferAppender appender(model);
    embedImages(model, appender, report.warnings);
    for (const GltfPrimitive& p : scene.primitives) rewritePrimitive(p, model, appender, report);
    dropOrphanWeights(model);
    keepEmptyObjects(source, model);
    model.asset.generator = "wrinkle tangents" + (model.asset.generator.empty() ? "" : " (from " + model.asset.generator + ")");
    writeAtomically(out, model, extension == ".glb");
    return report;
}

} // namespace wrinkle::io
