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
#include "io/gltf/loader.h"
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
    const char* id;      // the rule's name in validator_outcomes.txt
    const char* code;    // regex over the code
    const char* pointer; // regex over the pointer
    bool whenDrawn;
    const char* why;
};
const FatalRule kFatal[] = {
    {"json", "INVALID_JSON", ".*", false, "the JSON cannot be parsed (a byte-order mark included: §3.1 forbids it)"},
    {"glb", "GLB_.*", ".*", false, "the GLB container is malformed (§4.4.3): no JSON chunk can be trusted"},
    {"version", "UNKNOWN_ASSET_MAJOR_VERSION|ASSET_MIN_VERSION_GREATER_THAN_VERSION", ".*", false,
     "not a glTF 2.0 asset"},
    {"version-pattern", "PATTERN_MISMATCH", "/asset/version", false, "asset.version is not a version"},
    {"not-gltf", "UNDEFINED_PROPERTY|TYPE_MISMATCH", "/?|/asset", false, "no root object or no asset: not glTF"},
    {"node-loop", "NODE_LOOP", ".*", false, "nodes must form strict trees (§3.7.3); a walk would never end"},
    {"node-reference", "UNRESOLVED_REFERENCE", "/scenes/\\d+/nodes/\\d+|/nodes/\\d+/(children/\\d+|mesh|camera)",
     false, "the node tree names nodes, meshes or cameras that do not exist"},
    {"primitive-reference", "UNRESOLVED_REFERENCE",
     "/meshes/\\d+/primitives/\\d+/(attributes/[A-Z_0-9]+|indices|material)", true,
     "a drawn primitive reads an accessor or material that does not exist"},
    {"index", "ACCESSOR_INDEX_OOB|ACCESSOR_INDEX_PRIMITIVE_RESTART", ".*", true, "an index names no vertex"},
    {"format", "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT|MESH_PRIMITIVE_INDICES_ACCESSOR_INVALID_FORMAT",
     ".*", true, "an attribute or the indices of a drawn primitive cannot be read as what they are"},
    {"data", "ACCESSOR_TOO_LONG|BUFFER_VIEW_TOO_LONG|ACCESSOR_INVALID_FLOAT", ".*", true,
     "drawn data lies outside its buffer or is NaN/infinite"},
};

// Why a file the rules above let through may still be refused; each is a limit that is said, not a crash.
struct ToleratedReason {
    const char* id;      // the reason's name in validator_outcomes.txt
    const char* message; // regex searched in the error message
    const char* why;
};
const ToleratedReason kTolerated[] = {
    {"points-lines", "mode \\d \\((POINTS|LINES|LINE_LOOP|LINE_STRIP)\\)",
     "wrinkle draws triangles only (points and lines refused)"},
    {"extension", "requires the extension", "a required extension wrinkle does not implement"},
    {"min-version", "asset.minVersion is", "minVersion above 2.0: the file says a 2.0 reader must not load it"},
    {"no-buffer-data", "reads buffer \\d+, which",
     "a drawn primitive reads a buffer with no data (no uri, remote or missing file): nothing to draw"},
    {"image-view", "image \\d+: buffer view", "an image's bytes must lie in its buffer before tinygltf copies them"},
    {"checked-data",
     "reaches past|out of range|does not exist|is NaN|is not in \\[|byteStride \\d|components per element|"
     "elements, POSITION has",
     "drawn data the loader checks and refuses where the validator reports another error"},
    {"tinygltf",
     "Failed to decode|invalid bufferView|Unsupported `type`|property is missing|does not contain an JSON object|"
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

// What became of one file: "loads", "report:<rule id>" (refused, as the report demands), "limit:<reason id>"
// (refused for a listed limit) or "unlisted" (refused for no listed reason: a failure).
struct Outcome {
    std::string name, outcome;
    bool loadedWithErrors = false;
    double seconds = 0.0;
};

Outcome loadOne(const fs::path& file, const fs::path& root) {
    Outcome o{fs::relative(file, root).string(), "", false, 0.0};
    SCOPED_TRACE(o.name);
    const fs::path reportPath = file.string() + ".report.json";
    EXPECT_TRUE(fs::exists(reportPath));
    const Json report = Json::parse(std::ifstream(reportPath));
    const FatalRule* fatal = fatalRule(report);
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    try {
        GltfScene scene = loadGltf(file);
        expectFiniteMeshes(scene, o.name);
    } catch (const Error& e) {
        error = e.what();
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (error.empty()) {
        EXPECT_EQ(fatal, nullptr) << "loaded although the report says: " << (fatal ? fatal->why : "");
        o.loadedWithErrors = report["issues"].value("numErrors", 0) > 0;
        o.outcome = "loads";
        return o;
    }
    EXPECT_EQ(error.rfind(file.string() + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find_first_of("\r\n"), std::string::npos) << error;
    if (fatal) {
        o.outcome = std::string("report:") + fatal->id;
        return o;
    }
    const ToleratedReason* tolerated = toleratedReason(error);
    EXPECT_NE(tolerated, nullptr) << "refused for no listed reason: " << error;
    o.outcome = tolerated ? std::string("limit:") + tolerated->id : "unlisted";
    if (tolerated)
        std::printf("  refused, %s: %s\n", tolerated->why, error.substr(root.string().size() + 1).c_str());
    return o;
}

// tests/badinput/validator_outcomes.txt: "<outcome> <file>" per line, '#' starts a comment.
std::map<std::string, std::string> expectedOutcomes() {
    const fs::path path = test::sourceDir() / "tests" / "badinput" / "validator_outcomes.txt";
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot read " << path;
    std::map<std::string, std::string> expected;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const std::size_t space = line.find(' ');
        expected[line.substr(space + 1)] = line.substr(0, space);
    }
    return expected;
}

TEST(GltfBadInput, EveryValidatorFileLoadsOrIsRefusedInOneLine) {
    const fs::path root = test::sharedAsset("glTF-Validator_test_data/base_data");
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_EQ(files.size(), 263u);

    std::map<std::string, std::string> expected = expectedOutcomes();
    EXPECT_EQ(expected.size(), files.size()); // goes on: each file missing from the list is named below
    std::map<std::string, int> perOutcome;
    std::size_t loadedWithErrors = 0;
    Outcome slowest;
    for (const fs::path& file : files) {
        Outcome o = loadOne(file, root);
        const std::size_t colon = o.outcome.find(':');
        ++perOutcome[o.outcome.substr(0, colon)];
        if (colon != std::string::npos) ++perOutcome[o.outcome];
        loadedWithErrors += o.loadedWithErrors;
        if (o.seconds > slowest.seconds) slowest = o;
        // Each file in the class it was measured in: a loader that refused everything, or refused a file
        // for another reason, fails here and names the file. The line to put in the list, if the change
        // is meant, is in the message.
        EXPECT_EQ(o.outcome, expected[o.name]) << "validator_outcomes.txt: " << o.outcome << " " << o.name;
    }
    std::printf("%zu files: %d loaded (%zu of them with validator errors in what is not drawn), %d refused "
                "as the report demands, %d refused for a listed limit; slowest %.3f s (%s)\n",
                files.size(), perOutcome["loads"], loadedWithErrors, perOutcome["report"], perOutcome["limit"],
                slowest.seconds, slowest.name.c_str());
    for (const auto& [outcome, count] : perOutcome)
        if (outcome.find(':') != std::string::npos) std::printf("  %3d  %s\n", count, outcome.c_str());
    RecordProperty("files", std::to_string(files.size()));
    RecordProperty("loaded", std::to_string(perOutcome["loads"]));
    RecordProperty("rejected_fatal", std::to_string(perOutcome["report"]));
    RecordProperty("rejected_tolerated", std::to_string(perOutcome["limit"]));
    // The counts of the list, measured with tinygltf 2.7: the walk cannot pass with every file refused.
    EXPECT_EQ(perOutcome["loads"], 185); // 184 before KHR_materials_unlit was read (issue 14)
    EXPECT_EQ(perOutcome["report"], 48);
    EXPECT_EQ(perOutcome["limit"], 30);
    EXPECT_EQ(perOutcome["unlisted"], 0);
    EXPECT_EQ(loadedWithErrors, 118u); // loaded although the report has errors, all in what is not drawn
    // A hang guard, not a speed bound (speed is measured in benchmarks): measured 0.004 s (Release).
    EXPECT_LT(slowest.seconds, 10.0) << "a file took long enough to look like a hang";
}

} // namespace
} // namespace wrinkle::io
