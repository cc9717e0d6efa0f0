// Reading a .gltf/.glb file into a tinygltf::Model without trusting it (glTF 2.0 §4.4 GLB, §3.6 buffers,
// §3.8 images). tinygltf parses the JSON; what it would index without checking (an image's buffer view)
// is checked first here, files are read through callbacks that refuse anything but regular files of
// bounded size, and images are kept encoded until a drawn texture needs their pixels.
#include "io/gltf/document.h"

#include <cstring>
#include <memory>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/file_bytes.h"

namespace wrinkle::io::gltf {

namespace fs = std::filesystem;

void Source::fail(const std::string& reason) const { throw Error(path.string() + ": " + reason); }

std::string Source::reasonOf(const std::exception& failure) const {
    std::string text = failure.what(), prefix = path.string() + ": ";
    return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
}

namespace {

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && (text.back() == ' ' || text.back() == '.')) text.pop_back();
    return text;
}

// tinygltf's file-system callbacks. tinygltf looks a relative uri up in the file's folder and then in
// the current directory: only the first is allowed (a model must not pick up files from wherever it is
// opened).
struct FileSystemContext {
    std::string folder; // absolute, ends without '/'
    std::uintmax_t limit = 0;
};

bool fileExists(const std::string& candidate, void* user) {
    const auto* context = static_cast<const FileSystemContext*>(user);
    if (candidate.compare(0, context->folder.size() + 1, context->folder + "/") != 0) return false;
    std::error_code ec;
    return fs::is_regular_file(candidate, ec);
}

std::string expandFilePath(const std::string& path, void*) { return path; } // no ~ or $VAR expansion

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    std::string error;
    if (readBoundedFile(path, static_cast<const FileSystemContext*>(user)->limit, *out, error)) return true;
    if (err) *err += error;
    return false;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "wrinkle never writes files while reading a model";
    return false;
}

// The image hook: keep the encoded bytes (decodeImage() reads them). It checks that a buffer view's
// bytes lie inside their buffer, which tinygltf does not (the pre-flight check already did; this guards
// the hook on its own).
struct ImageHookContext {
    const tinygltf::Model* model = nullptr;
};

bool keepEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                      const unsigned char* bytes, int size, void* user) {
    const tinygltf::Model& model = *static_cast<const ImageHookContext*>(user)->model;
    if (image->bufferView >= 0) {
        const auto& view = model.bufferViews.at(std::size_t(image->bufferView));
        const auto& buffer = model.buffers.at(std::size_t(view.buffer));
        if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset) {
            if (err) *err += "image " + std::to_string(index) + ": its buffer view lies outside its buffer";
            return false;
        }
    }
    image->image.assign(bytes, bytes + (size > 0 ? size : 0));
    image->width = image->height = image->component = 0;
    image->bits = 0; // encoded, not pixels
    return true;
}

std::uint64_t unsignedField(const Json& object, const char* key, std::uint64_t fallback, bool& ok) {
    auto it = object.find(key);
    if (it == object.end()) return fallback;
    if (!it->is_number_unsigned()) {
        ok = false;
        return 0;
    }
    return it->get<std::uint64_t>();
}

// What tinygltf follows without checking: image -> buffer view -> buffer, and the view's byte range.
void preflight(const Source& source, const Json& root) {
    if (!root.is_object()) return; // tinygltf says what is wrong
    auto section = [&](const char* key) -> const Json* {
        auto it = root.find(key);
        return it != root.end() && it->is_array() ? &*it : nullptr;
    };
    const Json* images = section("images");
    if (!images) return;
    const Json* views = section("bufferViews");
    const Json* buffers = section("buffers");
    for (std::size_t i = 0; i < images->size(); ++i) {
        const Json& image = (*images)[i];
        if (!image.is_object() || !image.contains("bufferView")) continue;
        bool ok = true;
        std::uint64_t v = unsignedField(image, "bufferView", 0, ok);
        std::string what = "image " + std::to_string(i) + ": ";
        if (!ok || !views || v >= views->size()) source.fail(what + "buffer view does not exist");
        const Json& view = (*views)[std::size_t(v)];
        if (!view.is_object()) source.fail(what + "buffer view " + std::to_string(v) + " is not an object");
        std::uint64_t b = unsignedField(view, "buffer", ~0ull, ok);
        std::uint64_t offset = unsignedField(view, "byteOffset", 0, ok);
        std::uint64_t length = unsignedField(view, "byteLength", 0, ok);
        if (!ok || !buffers || b >= buffers->size() || !(*buffers)[std::size_t(b)].is_object())
            source.fail(what + "buffer view " + std::to_string(v) + " names no valid buffer");
        std::uint64_t bufferLength = unsignedField((*buffers)[std::size_t(b)], "byteLength", 0, ok);
        if (!ok || offset > bufferLength || length > bufferLength - offset)
            source.fail(what + "buffer view " + std::to_string(v) + " reaches past the end of buffer " +
                        std::to_string(b));
    }
}

void checkVersionAndExtensions(const Source& source, const tinygltf::Model& model, std::vector<std::string>& warnings) {
    const std::string& version = model.asset.version;
    if (version.empty() || version[0] != '2' || (version.size() > 1 && version[1] != '.'))
        source.fail("asset.version is '" + version + "': only glTF 2.x files are read");
    const std::string& minVersion = model.asset.minVersion;
    if (!minVersion.empty() && minVersion != "2.0")
        source.fail("asset.minVersion is '" + minVersion + "': wrinkle reads glTF 2.0");
    // Extensions wrinkle reads; and those that only refine a material (drawn without them, with a warning).
    // Any other required extension may change the geometry (Draco, meshopt, instancing, or one unknown):
    // the spec says such a file must not be drawn.
    static const std::set<std::string> supported = {"KHR_mesh_quantization", "KHR_lights_punctual",
                                                    "KHR_materials_emissive_strength", "KHR_materials_unlit",
                                                    "KHR_texture_transform"};
    static const std::set<std::string> materialOnly = {
        "KHR_materials_clearcoat",    "KHR_materials_sheen",
        "KHR_materials_transmission", "KHR_materials_volume",      "KHR_materials_ior",
        "KHR_materials_specular",     "KHR_materials_iridescence", "KHR_materials_anisotropy",
        "KHR_materials_variants",     "KHR_materials_dispersion",  "KHR_materials_pbrSpecularGlossiness"};
    std::set<std::string> warned;
    for (const auto& extension : model.extensionsRequired) {
        if (supported.count(extension)) continue;
        if (!materialOnly.count(extension))
            source.fail("requires the extension " + extension + ", which wrinkle does not support");
        if (warned.insert(extension).second)
            warnings.push_back("requires " + extension + ", which only refines materials: drawn without it");
    }
}

} // namespace

tinygltf::Model readDocument(Source& source, std::vector<std::string>& warnings) {
    std::vector<unsigned char> bytes;
    std::string error;
    if (!readBoundedFile(source.path, source.limits.maxFileBytes, bytes, error)) source.fail(error);
    if (bytes.empty()) source.fail("the file is empty");
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (bytes.size() >= 0xFFFFFFF0u) source.fail("the file is larger than 4 GiB");

    fs::path folder = fs::absolute(source.path).lexically_normal().parent_path();
    FileSystemContext files{folder.string(), source.limits.maxFileBytes};
    while (files.folder.size() > 1 && files.folder.back() == '/') files.folder.pop_back();
    tinygltf::FsCallbacks callbacks{&fileExists, &expandFilePath, &readWholeFile, &refuseWrite, &files};

    GlbLayout layout;
    std::string json = binary ? checkedGlbJson(source, bytes, layout)
                              : std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (json.size() >= 3 && std::memcmp(json.data(), "\xEF\xBB\xBF", 3) == 0)
        source.fail("the JSON begins with a byte-order mark, which glTF forbids (§3.1: UTF-8 without BOM)");
    Json root = Json::parse(json, nullptr, /*allow_exceptions=*/false);
    if (!root.is_discarded()) {
        bool changed = replaceUnavailableBuffers(source, root, binary, layout.binOffset != 0, files.folder);
        changed = integralNumbersAsIntegers(root) || changed;
        for (const auto& [index, reason] : source.unavailableBuffers)
            warnings.push_back("buffer " + std::to_string(index) + " " + reason + ": whatever reads it is refused");
        preflight(source, root);
        if (changed) json = root.dump();
        if (binary && (changed || layout.unknownChunks || layout.trailingBytes)) bytes = rebuiltGlb(bytes, json, layout);
    }

    tinygltf::Model model;
    ImageHookContext hook{&model};
    tinygltf::TinyGLTF reader;
    reader.SetFsCallbacks(callbacks);
    reader.SetImageLoader(&keepEncodedImage, &hook);
    std::string err, warn;
    bool ok = false;
    try {
        ok = binary ? reader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()),
                                                  files.folder)
                    : reader.LoadASCIIFromString(&model, &err, &warn, json.c_str(), unsigned(json.size()),
                                                 files.folder);
    } catch (const std::exception& e) {
        source.fail("malformed glTF: " + oneLine(e.what()));
    }
    if (!ok) source.fail(err.empty() ? "tinygltf cannot read it" : oneLine(err));
    if (!warn.empty()) warnings.push_back(oneLine(warn));
    checkVersionAndExtensions(source, model, warnings);
    return model;
}

} // namespace wrinkle::io::gltf
