// `wrinkle tangents` run as a user runs it (glTF 2.0 §3.7.2.1 TANGENT): the real binary on the Khronos
// NormalTangentTest model, the output read back by io::loadGltf and compared with what the builder makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/gltf/loader.h"
#include "support/gltf_builder.h"
#include "support/test_env.h"

namespace wrinkle {
namespace {

namespace fs = std::filesystem;

using test::CliRun;

std::string q(const fs::path& p) { return test::quoted(p); }

CliRun tangents(const std::string& arguments) { return test::runWrinkle("tangents " + arguments); }

std::size_t lines(const std::string& text) { return std::size_t(std::count(text.begin(), text.end(), '\n')); }

TEST(TangentsCli, HelpAndUsage) {
    CliRun help = tangents("--help");
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.output.find("usage: wrinkle tangents"), std::string::npos);
    EXPECT_NE(help.output.find("-dP/dv"), std::string::npos);
    CliRun none = tangents("");
    EXPECT_EQ(none.code, 2);
    EXPECT_EQ(lines(none.output), 1u) << none.output;
    CliRun usage;
    usage.code = test::runCommand(q(test::wrinkleBinary()) + " --help", &usage.output);
    EXPECT_NE(usage.output.find("tangents"), std::string::npos);
}

TEST(TangentsCli, NormalTangentTestGetsOurTangentsWithSplitVertices) {
    auto dir = test::outputDir("TangentsCli_normaltangent");
    const fs::path in = test::sharedAsset("NormalTangentTest/NormalTangentTest.glb");
    const fs::path out = dir / "out.glb";
    CliRun r = tangents(q(in) + " " + q(out));
    ASSERT_EQ(r.code, 0) << r.output;
    std::printf("%s", r.output.c_str());
    EXPECT_NE(r.output.find("1 primitive(s) rewritten"), std::string::npos) << r.output;

    io::GltfLoadOptions regenerate;
    regenerate.regenerateTangents = true;
    const io::GltfScene expected = io::loadGltf(in, regenerate);
    const io::GltfScene written = io::loadGltf(out);
    ASSERT_EQ(written.primitives.size(), 1u);
    ASSERT_EQ(written.draws.size(), expected.draws.size());
    const io::GltfPrimitive& p = written.primitives[0];
    EXPECT_EQ(p.tangents, io::TangentSource::Supplied);
    const Mesh& a = *p.mesh;
    const Mesh& b = *expected.primitives[0].mesh;
    const std::size_t split = expected.primitives[0].splitVertices;
    RecordProperty("split_vertices", std::to_string(split));
    EXPECT_EQ(split, 0u); // measured: the file already has separate vertices where its uvs mirror
    EXPECT_EQ(a.vertices.size(), 3983u + split);
    EXPECT_NE(r.output.find("vertices 3983 -> " + std::to_string(3983 + split) + " (" + std::to_string(split) +
                            " split"),
              std::string::npos)
        << r.output;
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.indices, b.indices);
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        ASSERT_EQ(a.vertices[i].position, b.vertices[i].position) << i;
        ASSERT_EQ(a.vertices[i].uv, b.vertices[i].uv) << i;
        ASSERT_LT(glm::length(a.vertices[i].normal - b.vertices[i].normal), 1e-6f) << i;
        ASSERT_LT(glm::length(glm::vec3(a.vertices[i].tangent - b.vertices[i].tangent)), 1e-6f) << i;
        ASSERT_EQ(a.vertices[i].tangent.w, b.vertices[i].tangent.w) << i;
    }
    // Materials and their textures survive (images are carried into the one buffer).
    ASSERT_EQ(written.materials.size(), 1u);
    ASSERT_TRUE(written.materials[0].normal.image);
    EXPECT_EQ(written.materials[0].normal.image->pixels, expected.materials[0].normal.image->pixels);
    EXPECT_TRUE(written.materials[0].doubleSided);

    // Again without --force: refused, OUT untouched; with --force: replaced. A .gltf output loads the same.
    const auto size = fs::file_size(out);
    CliRun again = tangents(q(in) + " " + q(out));
    EXPECT_EQ(again.code, 2);
    EXPECT_NE(again.output.find("--force"), std::string::npos);
    EXPECT_EQ(fs::file_size(out), size);
    EXPECT_EQ(tangents(q(in) + " " + q(out) + " --force").code, 0);
    ASSERT_EQ(tangents(q(in) + " " + q(dir / "out.gltf")).code, 0);
    EXPECT_EQ(io::loadGltf(dir / "out.gltf").primitives.at(0).mesh->vertices.size(), a.vertices.size());
    for (const auto& entry : fs::directory_iterator(dir)) // no temporary file left behind
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

// Two quads side by side sharing their middle edge, the right one's uvs mirrored in u (as a symmetric
// model's are): the builder splits the 2 shared vertices, and the output has 6 + 2 vertices.
TEST(TangentsCli, MirroredUvsAreSplitAndTheCountsSaySo) {
    auto dir = test::outputDir("TangentsCli_split");
    test::GltfBuilder b;
    const std::vector<float> p = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
    const std::vector<float> n = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::vector<float> uv = {0, 1, 1, 1, 0, 1, 0, 0, 1, 0, 0, 0};
    const std::vector<std::uint16_t> idx = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    b.mesh({test::GltfBuilder::primitive(
        {{"POSITION", b.floats(p, "VEC3")}, {"NORMAL", b.floats(n, "VEC3")}, {"TEXCOORD_0", b.floats(uv, "VEC2")}},
        b.add(idx, 5123, "SCALAR"))});
    const fs::path in = b.write(dir, "mirrored"), out = dir / "out.gltf";
    CliRun r = tangents(q(in) + " " + q(out));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("vertices 6 -> 8 (2 split"), std::string::npos) << r.output;
    const io::GltfScene written = io::loadGltf(out);
    const Mesh& m = *written.primitives.at(0).mesh;
    EXPECT_EQ(written.primitives[0].tangents, io::TangentSource::Supplied);
    ASSERT_EQ(m.vertices.size(), 8u);
    for (std::size_t t = 0; t < 4; ++t) // left quad right-handed, mirrored right quad left-handed
        for (std::size_t c = 0; c < 3; ++c)
            EXPECT_EQ(m.vertices[m.indices[3 * t + c]].tangent.w, t < 2 ? 1.0f : -1.0f) << t;
}

TEST(TangentsCli, BadInputGivesExit1AndOneLine) {
    auto dir = test::outputDir("TangentsCli_bad");
    const fs::path broken = dir / "broken.gltf";
    std::ofstream(broken) << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": [ ";
    for (const auto& [arguments, name] :
         {std::pair{q(broken) + " " + q(dir / "out.glb"), broken.string()},
          std::pair{q(dir / "missing.glb") + " " + q(dir / "out.glb"), (dir / "missing.glb").string()},
          std::pair{q(broken) + " " + q(broken) + " --force", broken.string()}}) {
        CliRun r = tangents(arguments);
        EXPECT_EQ(r.code, 1) << arguments << "\n" << r.output;
        EXPECT_EQ(lines(r.output), 1u) << r.output;
        EXPECT_NE(r.output.find(name + ": "), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(dir / "out.glb"));
    }
    // A model with lines only cannot be drawn, so it cannot be given tangents either.
    test::GltfBuilder b;
    b.mesh({test::GltfBuilder::primitive({{"POSITION", b.floats({0, 0, 0, 1, 0, 0}, "VEC3")}}, -1, 1)});
    CliRun lines1 = tangents(q(b.write(dir, "lines")) + " " + q(dir / "out.glb"));
    EXPECT_EQ(lines1.code, 1) << lines1.output;
    EXPECT_EQ(lines(lines1.output), 1u) << lines1.output;
    std::size_t leftovers = 0;
    for (const auto& entry : fs::directory_iterator(dir)) leftovers += entry.path().extension() == ".glb";
    EXPECT_EQ(leftovers, 0u);
}

} // namespace
} // namespace wrinkle
