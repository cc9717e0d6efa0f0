// Materials, textures and samplers (glTF 2.0 §3.9 metallic-roughness materials, §3.8 textures): factors,
// base colour (sRGB), normal, metallic-roughness and occlusion (data) and emissive (sRGB) textures decoded,
// KHR_materials_emissive_strength and KHR_materials_unlit read, samplers reduced to the renderer's repeat /
// clamp-to-edge choice.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "io/gltf/convert.h"

namespace wrinkle::io::gltf {

void requireFinite(const Source& source, const std::vector<double>& values, const std::string& what) {
    for (double v : values)
        if (!std::isfinite(v)) source.fail(what + " holds NaN or infinity");
}

namespace {

// The glTF image a texture reads and the sampler it reads it with, both checked.
struct TextureRef {
    int image = -1;
    const tinygltf::Sampler* sampler = nullptr; // nullptr: the default sampler (repeat)
};

TextureRef textureRef(const Source& source, const tinygltf::Model& model, int texture, const std::string& what) {
    if (texture < 0 || std::size_t(texture) >= model.textures.size())
        source.fail(what + ": texture " + std::to_string(texture) + " does not exist");
    const tinygltf::Texture& t = model.textures[std::size_t(texture)];
    // §3.8.2: without `source` an extension should supply the image; none that wrinkle reads does, so
    // the texture is left out (image -1) rather than the whole model.
    if (t.source >= 0 && std::size_t(t.source) >= model.images.size())
        source.fail(what + ": texture " + std::to_string(texture) + " reads image " + std::to_string(t.source) +
                    ", which does not exist");
    TextureRef ref{t.source, nullptr};
    if (t.sampler >= 0) {
        if (std::size_t(t.sampler) >= model.samplers.size())
            source.fail(what + ": texture " + std::to_string(texture) + " names sampler " +
                        std::to_string(t.sampler) + ", which does not exist");
        ref.sampler = &model.samplers[std::size_t(t.sampler)];
    }
    return ref;
}

// `count` finite numbers from a KHR_texture_transform field into `out` (absent: `out` keeps its default).
void readNumbers(const Source& source, const tinygltf::Value& object, const char* field, int count, float* out,
                 const std::string& what) {
    if (!object.Has(field)) return;
    const tinygltf::Value& v = object.Get(field);
    const std::string message = what + ": KHR_texture_transform " + field + " must be " +
                                (count == 1 ? "a finite number" : std::to_string(count) + " finite numbers");
    if (count == 1) {
        if (!(v.IsNumber() || v.IsInt()) || !std::isfinite(v.GetNumberAsDouble())) source.fail(message);
        out[0] = float(v.GetNumberAsDouble());
        return;
    }
    if (!v.IsArray() || v.ArrayLen() != std::size_t(count)) source.fail(message);
    for (int i = 0; i < count; ++i) {
        const tinygltf::Value& e = v.Get(i);
        if (!(e.IsNumber() || e.IsInt()) || !std::isfinite(e.GetNumberAsDouble()) ||
            std::abs(e.GetNumberAsDouble()) > 1e9)
            source.fail(message);
        out[i] = float(e.GetNumberAsDouble());
    }
}

// KHR_texture_transform on one textureInfo: offset, rotation, scale and the texCoord it may override.
void readTextureTransform(const Source& source, const tinygltf::ExtensionMap& extensions, const std::string& what,
                          GltfTexture& out) {
    auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end()) return;
    const tinygltf::Value& t = it->second;
    if (!t.IsObject()) source.fail(what + ": KHR_texture_transform must be an object");
    readNumbers(source, t, "offset", 2, &out.transform.offset.x, what);
    readNumbers(source, t, "rotation", 1, &out.transform.rotation, what);
    readNumbers(source, t, "scale", 2, &out.transform.scale.x, what);
    if (t.Has("texCoord")) {
        const tinygltf::Value& c = t.Get("texCoord");
        if (!c.IsInt() || c.GetNumberAsInt() < 0 || c.GetNumberAsInt() > 1 << 16)
            source.fail(what + ": KHR_texture_transform texCoord must be an integer >= 0");
        out.texCoord = c.GetNumberAsInt();
    }
}

// What a textureInfo asks for, read once per material.
struct TextureRead {
    bool decode = true;
    bool transforms = true; // GltfLoadOptions::textureTransforms
};

GltfTexture loadTexture(const Source& source, const tinygltf::Model& model, int texture, int texCoord,
                        const tinygltf::ExtensionMap& extensions, TextureRead read, ImageCache& images,
                        const std::string& what, std::vector<std::string>& warnings) {
    GltfTexture out;
    out.texCoord = texCoord;
    if (texture < 0) return out;
    if (read.transforms) readTextureTransform(source, extensions, what, out);
    TextureRef ref = textureRef(source, model, texture, what);
    if (ref.image < 0) {
        warnings.push_back(what + ": texture " + std::to_string(texture) + " has no source image; drawn without it");
        return out;
    }
    if (ref.sampler) {
        const int s = ref.sampler->wrapS, t = ref.sampler->wrapT;
        out.clampToEdge = s == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE && t == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        if (!out.clampToEdge && (s != TINYGLTF_TEXTURE_WRAP_REPEAT || t != TINYGLTF_TEXTURE_WRAP_REPEAT))
            warnings.push_back(what + ": sampler wrap " + std::to_string(s) + "/" + std::to_string(t) +
                               " is drawn as REPEAT (the renderer repeats or clamps both axes alike)");
    }
    if (read.decode) out.image = images.get(ref.image);
    return out;
}

float channelMean(const Image8& image, int channel) {
    double sum = 0.0;
    for (std::size_t i = std::size_t(channel); i < image.pixels.size(); i += 4) sum += image.pixels[i];
    return float(sum / (double(image.width) * double(image.height) * 255.0));
}

float clamped(double v, float lo, float hi) { return float(std::fmin(std::fmax(v, double(lo)), double(hi))); }

// emissiveFactor (§3.9.5) times KHR_materials_emissive_strength's emissiveStrength (default 1).
void convertEmission(const Source& source, const tinygltf::Material& m, const std::string& what, GltfMaterial& out) {
    if (m.emissiveFactor.size() != 3) return; // tinygltf fills the default (0, 0, 0); anything else is no emission
    float strength = 1.0f;
    auto it = m.extensions.find("KHR_materials_emissive_strength");
    if (it != m.extensions.end() && it->second.IsObject() && it->second.Has("emissiveStrength")) {
        const tinygltf::Value& v = it->second.Get("emissiveStrength");
        const double s = v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : -1.0;
        if (!(std::isfinite(s) && s >= 0.0 && s < 1e9))
            source.fail(what + ": KHR_materials_emissive_strength emissiveStrength must be a finite number >= 0");
        strength = float(s);
    }
    for (int c = 0; c < 3; ++c) out.emissiveFactor[c] = clamped(m.emissiveFactor[std::size_t(c)], 0.0f, 1.0f) * strength;
}

GltfMaterial convertMaterial(const Source& source, const tinygltf::Model& model, int index,
                             const GltfLoadOptions& options, ImageCache& images, std::vector<std::string>& warnings) {
    const bool decode = options.decodeTextures, transforms = options.textureTransforms;
    const tinygltf::Material& m = model.materials[std::size_t(index)];
    const std::string what = "material " + std::to_string(index);
    const auto& pbr = m.pbrMetallicRoughness;
    requireFinite(source, pbr.baseColorFactor, what + " baseColorFactor");
    requireFinite(source, {pbr.metallicFactor, pbr.roughnessFactor, m.normalTexture.scale, m.alphaCutoff,
                           m.occlusionTexture.strength},
                  what + " factors");
    requireFinite(source, m.emissiveFactor, what + " emissiveFactor");
    if (pbr.baseColorFactor.size() != 4) source.fail(what + ": baseColorFactor must have 4 values");

    GltfMaterial out;
    out.name = m.name;
    for (int c = 0; c < 4; ++c) out.baseColorFactor[c] = clamped(pbr.baseColorFactor[std::size_t(c)], 0.0f, 1.0f);
    out.metallic = clamped(pbr.metallicFactor, 0.0f, 1.0f);
    out.roughness = clamped(pbr.roughnessFactor, 0.0f, 1.0f);
    out.baseColor = loadTexture(source, model, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                pbr.baseColorTexture.extensions, {decode, transforms}, images,
                                what + " baseColorTexture", warnings);
    out.normal = loadTexture(source, model, m.normalTexture.index, m.normalTexture.texCoord,
                             m.normalTexture.extensions, {decode && options.decodeNormalTextures, transforms}, images,
                             what + " normalTexture", warnings);
    out.normalScale = float(m.normalTexture.scale);
    if (options.perTexelMetallicRoughness) {
        out.metallicRoughness = loadTexture(source, model, pbr.metallicRoughnessTexture.index,
                                            pbr.metallicRoughnessTexture.texCoord, pbr.metallicRoughnessTexture.extensions,
                                            {decode && options.decodeMetallicRoughness, transforms}, images,
                                            what + " metallicRoughnessTexture", warnings);
    } else if (pbr.metallicRoughnessTexture.index >= 0 && decode && options.decodeMetallicRoughness) {
        // The renderer has one metallic and one roughness per object: the texture's means stand in for it.
        TextureRef ref = textureRef(source, model, pbr.metallicRoughnessTexture.index,
                                    what + " metallicRoughnessTexture");
        if (ref.image >= 0) {
            std::shared_ptr<const Image8> mr = images.get(ref.image);
            out.roughness *= channelMean(*mr, 1);
            out.metallic *= channelMean(*mr, 2);
        }
        warnings.push_back(what + ": metallicRoughnessTexture averaged to metallic " + std::to_string(out.metallic) +
                           ", roughness " + std::to_string(out.roughness) + " (no per-texel metallic/roughness)");
    }
    if (m.occlusionTexture.index >= 0) {
        out.occlusionImage = textureRef(source, model, m.occlusionTexture.index, what + " occlusionTexture").image;
        out.occlusionStrength = clamped(m.occlusionTexture.strength, 0.0f, 1.0f);
        out.occlusion = loadTexture(source, model, m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                    m.occlusionTexture.extensions, {decode, transforms}, images,
                                    what + " occlusionTexture", warnings);
    }
    convertEmission(source, m, what, out);
    out.emissive = loadTexture(source, model, m.emissiveTexture.index, m.emissiveTexture.texCoord,
                               m.emissiveTexture.extensions,
                               {decode && out.emissiveFactor != glm::vec3(0.0f), transforms}, images,
                               what + " emissiveTexture", warnings);
    out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
    out.doubleSided = m.doubleSided;
    out.alphaCutoff = clamped(m.alphaCutoff, 0.0f, 1.0f);
    if (m.alphaMode == "MASK") out.alphaMode = GltfMaterial::Alpha::Mask;
    else if (m.alphaMode == "BLEND") out.alphaMode = GltfMaterial::Alpha::Blend;
    else if (m.alphaMode != "OPAQUE")
        warnings.push_back(what + ": unknown alphaMode '" + m.alphaMode + "' is drawn opaque");
    return out;
}

} // namespace

namespace {
// The TEXCOORD_n a textureInfo reads: its texCoord, unless KHR_texture_transform overrides it (checked later,
// by convertMaterial; an unreadable override is left to it).
int readTexCoord(int texCoord, const tinygltf::ExtensionMap& extensions) {
    auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end() || !it->second.IsObject() || !it->second.Has("texCoord")) return texCoord;
    const tinygltf::Value& c = it->second.Get("texCoord");
    return c.IsInt() && c.GetNumberAsInt() >= 0 ? c.GetNumberAsInt() : texCoord;
}
} // namespace

int materialUvSet(const tinygltf::Model& model, int material, std::vector<std::string>& warnings) {
    if (material < 0 || std::size_t(material) >= model.materials.size()) return 0;
    const tinygltf::Material& m = model.materials[std::size_t(material)];
    const auto& base = m.pbrMetallicRoughness.baseColorTexture;
    const int normalSet = readTexCoord(m.normalTexture.texCoord, m.normalTexture.extensions);
    const int baseSet = readTexCoord(base.texCoord, base.extensions);
    (void)warnings; // the other sets a material reads: materialSecondUvSet
    return m.normalTexture.index >= 0 ? normalSet : base.index >= 0 ? baseSet : 0;
}

int materialSecondUvSet(const tinygltf::Model& model, int material, int uvSet, std::vector<std::string>& warnings) {
    if (material < 0 || std::size_t(material) >= model.materials.size()) return -1;
    const tinygltf::Material& m = model.materials[std::size_t(material)];
    const auto& pbr = m.pbrMetallicRoughness;
    auto read = [](const char* slot, const auto& info) {
        return std::tuple<const char*, int, int>{slot, info.index, readTexCoord(info.texCoord, info.extensions)};
    };
    const std::tuple<const char*, int, int> reads[] = {
        read("baseColorTexture", pbr.baseColorTexture), read("normalTexture", m.normalTexture),
        read("metallicRoughnessTexture", pbr.metallicRoughnessTexture), read("occlusionTexture", m.occlusionTexture),
        read("emissiveTexture", m.emissiveTexture)};
    int second = -1;
    for (const auto& [slot, texture, set] : reads) {
        if (texture < 0 || set == uvSet) continue;
        if (set <= 1) second = set;
        else
            warnings.push_back("material " + std::to_string(material) + " " + slot + " reads TEXCOORD_" +
                               std::to_string(set) + "; wrinkle reads two sets (0 and 1): drawn with TEXCOORD_" +
                               std::to_string(uvSet));
    }
    return second;
}

std::vector<int> imagesToDecode(const tinygltf::Model& model, const std::vector<bool>& drawn,
                                const GltfLoadOptions& options) {
    std::vector<int> images;
    if (!options.decodeTextures) return images;
    auto add = [&](int texture) { // unchecked here: convertMaterial reports bad indices in its own order
        if (texture < 0 || std::size_t(texture) >= model.textures.size()) return;
        const int image = model.textures[std::size_t(texture)].source;
        if (image >= 0 && std::size_t(image) < model.images.size() &&
            std::find(images.begin(), images.end(), image) == images.end())
            images.push_back(image);
    };
    for (std::size_t i = 0; i < model.materials.size() && i < drawn.size(); ++i) {
        if (!drawn[i]) continue;
        const tinygltf::Material& m = model.materials[i];
        add(m.pbrMetallicRoughness.baseColorTexture.index);
        if (options.decodeNormalTextures) add(m.normalTexture.index);
        if (options.decodeMetallicRoughness) add(m.pbrMetallicRoughness.metallicRoughnessTexture.index);
        add(m.occlusionTexture.index);
        if (m.emissiveFactor.size() == 3 && (m.emissiveFactor[0] > 0 || m.emissiveFactor[1] > 0 || m.emissiveFactor[2] > 0))
            add(m.emissiveTexture.index);
    }
    return images;
}

std::vector<GltfMaterial> convertMaterials(const Source& source, const tinygltf::Model& model,
                                           const std::vector<bool>& drawn, const GltfLoadOptions& options,
                                           ImageCache& images, std::vector<std::string>& warnings) {
    images.decodeAhead(imagesToDecode(model, drawn, options));
    // Only the materials that are drawn are checked and converted: an unused broken one harms nothing.
    std::vector<GltfMaterial> materials(model.materials.size());
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        if (i < drawn.size() && drawn[i])
            materials[i] = convertMaterial(source, model, int(i), options, images, warnings);
        else materials[i].name = model.materials[i].name;
    }
    return materials;
}

} // namespace wrinkle::io::gltf
