// io::loadGltf on every file of the glTF-Validator's test corpus (KhronosGroup/glTF-Validator test/base),
// judged by the validator's own report beside each file: a file whose errors make drawing impossible must be
// refused with one line naming it; every other file must load, or be refused only for a reason listed
// below; none may crash, hang, or give non-finite vertices. Label `badinput` (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/gltf_loader.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Validator errors (severity 0) that make drawing impossible. `pointer` is matched against the message's
// JSON pointer; `whenDrawn`: only when the report counts draw calls (drawCallCount > 0): the validator's
// files are minimal, so an accessor or buffer error in a file that draws is in what it draws, and the same
// error in a file that draws nothing harms nothing (wrinkle reads only what it draws).
struct FatalRule {
    const char* code;    // regex over the code
    const char* pointer; // regex over the pointer
    bool whenDrawn;
    const char* why;
};
const FatalRule kFatal[] = {
    {"INVALID_JSON", ".*", false, "the JSON cannot be parsed (a byte-order mark included: §3.1 forbids it)"},
    {"GLB_.*", ".*", false, "the GLB container is malformed (§4.4.3): no JSON chunk can be trusted"},
    {"UNKNOWN_ASSET_MAJOR_VERSION|ASSET_MIN_VERSION_GREATER_THAN_VERSION", ".*", false, "not a glTF 2.0 asset"},
    {"PATTERN_MISMATCH", "/asset/version", false, "asset.version is not a version"},
    {"UNDEFINED_PROPERTY|TYPE_MISMATCH", "/?|/asset", false, "no root object or no asset: not glTF"},
    {"NODE_LOOP", ".*", false, "nodes must form strict trees (§3.7.3); a walk would never end"},
    {"UNRESOLVED_REFERENCE", "/scenes/\\d+/nodes/\\d+|/nodes/\\d+/(children/\\d+|mesh|camera)", false,
     "the node tree names nodes, meshes or cameras that do not exist"},
    {"UNRESOLVED_REFERENCE", "/meshes/\\d+/primitives/\\d+/(attributes/[A-Z_0-9]+|indices|material)", true,
     "a drawn primitive reads an accessor or material that does not exist"},
    {"ACCESSOR_INDEX_OOB|ACCESSOR_INDEX_PRIMITIVE_RESTART", ".*", true, "an index names no vertex"},
    {"MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT|MESH_PRIMITIVE_INDICES_ACCESSOR_INVALID_FORMAT", ".*",
     true, "an attribute or the indices of a drawn primitive cannot be read as what they are"},
    {"ACCESSOR_TOO_LONG|BUFFER_VIEW_TOO_LONG|ACCESSOR_INVALID_FLOAT", ".*", true,
     "drawn data lies outside its buffer or is NaN/infinite"},
};

// Why a file the rules above let through may still be refused; each is a limit that is said, not a crash.
struct ToleratedReason {
    const char* message; // regex searched in the error message
    const char* why;
};
const ToleratedReason kTolerated[] = {
    {"mode \\d \\((POINTS|LINES|LINE_LOOP|LINE_STRIP)\\)", "wrinkle draws triangles only (points and lines refused)"},
    {"requires the extension", "a required extension wrinkle does not implement"},
    {"asset.minVersion is", "minVersion above 2.0: the file says a 2.0 reader must not load it"},
    {"reads buffer \\d+, which",
     "a drawn primitive reads a buffer with no data (no uri, remote or missing file): nothing to draw"},
    {"image \\d+: buffer view", "an image's bytes must lie in its buffer before tinygltf copies them"},
    {"reaches past|out of range|does not exist|is NaN|is not in \\[|byteStride \\d|components per element|"
     "elements, POSITION has",
     "drawn data the loader checks and refuses where the validator reports another error"},
    {"Failed to decode|invalid bufferView|Unsupported `type`|property is missing|does not contain an JSON object|"
     "is not a JSON object|number overflow|Neither required|tinygltf cannot read it|Invalid `byteLength'|"
     "byteStride' value|malformed glTF|parse error",
     "tinygltf 2.7 refuses it while parsing, also in objects nothing draws"},
};

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The first rule that one of the report's errors matches, or nullptr.
const FatalRule* fatalRule(const Json& report) {
    const bool draws = report.contains("info") && report["info"].value("drawCallCount", 0) > 0;
    for (const Json& m : report["issues"]["messages"]) {
        if (m.value("severity", 1) != 0) continue;
        const std::string code = m.value("code", ""), pointer = m.value("pointer", "");
        for (const FatalRule& rule : kFatal)
            if ((!rule.whenDrawn || draws) && std::regex_match(code, std::regex(rule.code)) &&
                std::regex_match(pointer, std::regex(rule.pointer)))
                return &rule;
    }
    return nullptr;
}

const ToleratedReason* toleratedReason(const std::string& message) {
    for (const ToleratedReason& t : kTolerated)
        if (std::regex_search(message, std::regex(t.message))) return &t;
    return nullptr;
}

void expectFiniteMeshes(const GltfScene& scene, const std::string& name) {
    for (const GltfPrimitive& p : scene.primitives)
        for (const Mesh* mesh : {p.mesh.get(), p.mirrorMesh.get()}) {
            if (!mesh) continue;
            for (const Vertex& v : mesh->vertices) {
                ASSERT_TRUE(finite(v.position)) << name;
                ASSERT_TRUE(finite(v.normal)) << name;
                ASSERT_TRUE(finite(glm::vec3(v.tangent)) && std::abs(v.tangent.w) == 1.0f) << name;
                ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f) << name;
                ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-3f) << name;
            }
            for (std::uint32_t i : mesh->indices) ASSERT_LT(i, mesh->vertices.size()) << name;
        }
    for (const GltfDraw& d : scene.draws) ASSERT_LT(std::size_t(d.primitive), scene.primitives.size()) << name;
}

TEST(GltfBadInput, EveryValidatorFileLoadsOrIsRefusedInOneLine) {
    const fs::path root = test::sharedAsset("glTF-Validator_test_data/base_data");
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_GT(files.size(), 250u);

    std::size_t loaded = 0, rejectedFatal = 0, rejectedTolerated = 0, loadedWithErrors = 0;
    std::map<std::string, int> perReason;
    double slowest = 0.0;
    std::string slowestName;
    for (const fs::path& file : files) {
        const std::string name = fs::relative(file, root).string();
        SCOPED_TRACE(name);
        const fs::path reportPath = file.string() + ".report.json";
        ASSERT_TRUE(fs::exists(reportPath));
        const Json report = Json::parse(std::ifstream(reportPath));
        const FatalRule* fatal = fatalRule(report);
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        try {
            GltfScene scene = loadGltf(file);
            expectFiniteMeshes(scene, name);
        } catch (const Error& e) {
            error = e.what();
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (seconds > slowest) slowest = seconds, slowestName = name;
        if (error.empty()) {
            EXPECT_EQ(fatal, nullptr) << "loaded although the report says: " << (fatal ? fatal->why : "");
            ++loaded;
            loadedWithErrors += report["issues"].value("numErrors", 0) > 0;
            continue;
        }
        EXPECT_EQ(error.rfind(file.string() + ": ", 0), 0u) << error;
        EXPECT_EQ(error.find_first_of("\r\n"), std::string::npos) << error;
        if (fatal) {
            ++rejectedFatal;
            ++perReason[std::string("fatal: ") + fatal->why];
            continue;
        }
        const ToleratedReason* tolerated = toleratedReason(error);
        EXPECT_NE(tolerated, nullptr) << "refused for no listed reason: " << error;
        if (!tolerated) continue;
        ++rejectedTolerated;
        std::printf("  refused, %s: %s\n", tolerated->why, error.substr(root.string().size() + 1).c_str());
        ++perReason[std::string("tolerated: ") + tolerated->why];
    }
    std::printf("%zu files: %zu loaded (%zu of them with validator errors in what is not drawn), %zu refused "
                "as the report demands, %zu refused for a listed limit; slowest %.3f s (%s)\n",
                files.size(), loaded, loadedWithErrors, rejectedFatal, rejectedTolerated, slowest, slowestName.c_str());
    for (const auto& [reason, count] : perReason) std::printf("  %3d  %s\n", count, reason.c_str());
    RecordProperty("files", std::to_string(files.size()));
    RecordProperty("loaded", std::to_string(loaded));
    RecordProperty("rejected_fatal", std::to_string(rejectedFatal));
    RecordProperty("rejected_tolerated", std::to_string(rejectedTolerated));
    EXPECT_LT(slowest, 10.0) << "a file took long enough to look like a hang";
}

} // namespace
} // namespace wrinkle::io
