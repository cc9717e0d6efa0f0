// The containers around a glTF model, checked before tinygltf parses them: the GLB chunk layout (glTF 2.0
// §4.4.3 "Structure", §4.4.3.2 chunks), the JSON encoding (§3.1: UTF-8 without a byte-order mark), and
// buffers (§3.6.1) that tinygltf would try to load eagerly and fail the whole file on although nothing
// drawn may read them: those are swapped for empty placeholders, and refused only when used.
#include <cctype>
#include <cmath>
#include <cstring>
#include <system_error>

#include "io/gltf/document.h"

namespace wrinkle::io::gltf {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kJson = 0x4E4F534Au, kBin = 0x004E4942u;

std::uint32_t u32(const std::vector<unsigned char>& bytes, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

void put32(std::vector<unsigned char>& out, std::uint32_t v) { // little-endian, as GLB stores it
    for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

// %XX escapes, as tinygltf decodes a uri before opening it.
std::string urlDecoded(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

bool hasScheme(const std::string& uri) {
    std::size_t i = 0;
    while (i < uri.size() && (std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' || uri[i] == '-' ||
                              uri[i] == '.'))
        ++i;
    return i > 1 && i < uri.size() && uri[i] == ':' && std::isalpha(static_cast<unsigned char>(uri[0]));
}

// Why buffer `index` cannot be loaded, or "" when tinygltf can load it (or should report it itself).
std::string unavailableReason(const Json& buffer, std::size_t index, bool binary, bool hasBin,
                              const fs::path& folder) {
    auto uri = buffer.find("uri");
    if (uri == buffer.end()) {
        if (!binary) return "has no uri (only the first buffer of a .glb may omit it)";
        if (index > 0) return "has no uri, and only the first buffer of a .glb is its BIN chunk";
        return hasBin ? "" : "is the .glb's BIN chunk, which the file lacks";
    }
    if (!uri->is_string()) return "";
    const std::string& text = uri->get_ref<const std::string&>();
    if (text.rfind("data:", 0) == 0) {
        for (const char* header : {"data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,"})
            if (text.rfind(header, 0) == 0) return "";
        return "is a data URI wrinkle does not decode (only base64 application/octet-stream or gltf-buffer)";
    }
    if (hasScheme(text) || (!text.empty() && text[0] == '/'))
        return "has the uri '" + text.substr(0, 80) + "', which is not a relative path (nothing is fetched)";
    const fs::path file = (folder / urlDecoded(text)).lexically_normal();
    const std::string prefix = folder.string() + "/";
    std::error_code ec;
    if (file.string().compare(0, prefix.size(), prefix) != 0) return "lies outside the model's folder";
    if (!fs::is_regular_file(file, ec)) return "is the file '" + text.substr(0, 80) + "', which does not exist";
    return "";
}

} // namespace

std::string checkedGlbJson(const Source& source, const std::vector<unsigned char>& bytes, GlbLayout& layout) {
    if (bytes.size() < 12) source.fail("the GLB header is cut short (" + std::to_string(bytes.size()) + " of 12 bytes)");
    if (u32(bytes, 4) != 2) source.fail("GLB version " + std::to_string(u32(bytes, 4)) + ": wrinkle reads version 2");
    // Bytes after the declared length are not part of the GLB (the validator only warns about them).
    if (u32(bytes, 8) > bytes.size())
        source.fail("the GLB header says " + std::to_string(u32(bytes, 8)) + " bytes; the file has " +
                    std::to_string(bytes.size()));
    const std::size_t size = u32(bytes, 8);
    std::string json;
    std::size_t offset = 12, index = 0;
    for (; offset < size; ++index) {
        const std::string chunk = "GLB chunk " + std::to_string(index);
        if (size - offset < 8) source.fail(chunk + ": its header is cut short");
        const std::uint32_t length = u32(bytes, offset), type = u32(bytes, offset + 4);
        if (length % 4 != 0) source.fail(chunk + ": length " + std::to_string(length) + " is not a multiple of 4");
        if (length > size - offset - 8)
            source.fail(chunk + " (" + std::to_string(length) + " bytes) reaches past the end of the file");
        if (index == 0) {
            if (type != kJson) source.fail("the first GLB chunk is not JSON");
            if (length == 0) source.fail("the GLB's JSON chunk is empty");
            json.assign(reinterpret_cast<const char*>(bytes.data() + offset + 8), length);
        } else if (type == kJson) {
            source.fail(chunk + " is a second JSON chunk");
        } else if (type == kBin) {
            if (index != 1) source.fail(chunk + " is a BIN chunk; only the second chunk may be");
            layout.binOffset = offset + 8;
            layout.binLength = length;
        } else {
            layout.unknownChunks = true; // §4.4.3.2: unknown chunk types are ignored
        }
        offset += 8 + std::size_t(length);
    }
    if (index == 0) source.fail("the GLB has no chunks");
    layout.trailingBytes = size < bytes.size();
    return json;
}

std::vector<unsigned char> rebuiltGlb(const std::vector<unsigned char>& bytes, std::string json,
                                      const GlbLayout& layout) {
    while (json.size() % 4 != 0) json += ' ';
    std::vector<unsigned char> out(bytes.begin(), bytes.begin() + 8); // magic and version
    const std::size_t bin = layout.binOffset ? 8 + layout.binLength : 0;
    put32(out, std::uint32_t(12 + 8 + json.size() + bin));
    put32(out, std::uint32_t(json.size()));
    put32(out, kJson);
    out.insert(out.end(), json.begin(), json.end());
    if (layout.binOffset) {
        put32(out, std::uint32_t(layout.binLength));
        put32(out, kBin);
        out.insert(out.end(), bytes.begin() + std::ptrdiff_t(layout.binOffset),
                   bytes.begin() + std::ptrdiff_t(layout.binOffset + layout.binLength));
    }
    return out;
}

bool integralNumbersAsIntegers(Json& value) {
    bool changed = false;
    if (value.is_number_float()) {
        const double d = value.get<double>();
        // §3.1 JSON numbers: 1.0 is the integer 1; tinygltf's integer properties refuse the float spelling.
        if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9007199254740992.0) {
            value = d < 0 ? Json(std::int64_t(d)) : Json(std::uint64_t(d));
            changed = true;
        }
    } else if (value.is_structured()) {
        for (Json& child : value) changed = integralNumbersAsIntegers(child) || changed;
    }
    return changed;
}

bool replaceUnavailableBuffers(Source& source, Json& root, bool binary, bool hasBin, const fs::path& folder) {
    auto buffers = root.find("buffers");
    if (!root.is_object() || buffers == root.end() || !buffers->is_array()) return false;
    bool changed = false;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        Json& buffer = (*buffers)[i];
        if (!buffer.is_object()) continue;
        std::string reason = unavailableReason(buffer, i, binary, hasBin, folder);
        if (reason.empty()) continue;
        source.unavailableBuffers[int(i)] = reason;
        // One zero byte (tinygltf decodes no empty data URI); readers check unavailableBuffers first.
        buffer = Json{{"byteLength", 1}, {"uri", "data:application/octet-stream;base64,AA=="}};
        changed = true;
    }
    return changed;
}

} // namespace wrinkle::io::gltf
