// Every shader x BRDF x variant compiles with glslang; compile errors name file and line.
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "gpu/gpu_fixture.h"
#include "render/modes.h"
#include "support/test_env.h"

namespace wrinkle::test {

TEST_F(GpuTest, EveryModeBrdfAndVariantCompilesAndBuildsAPipeline) {
    int built = 0, traced = 0;
    render::Renderer fresh(context(), compiler()); // its own pipeline map: nothing another test built counts
    for (const auto& mode : render::modes()) {
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            std::vector<std::string> variants{"none"};
            for (const auto& v : render::variants())
                if (std::find(v.modes.begin(), v.modes.end(), mode.name) != v.modes.end()) variants.push_back(v.name);
            for (const auto& variant : variants) {
                EXPECT_NO_THROW(fresh.preparePipeline({mode.name, brdf, variant}, VK_FORMAT_R8G8B8A8_SRGB,
                                                           VK_SAMPLE_COUNT_1_BIT))
                    << mode.name << " " << render::brdfName(brdf) << " " << variant;
                ++built;
                traced += mode.traced;
            }
        }
    }
    // Counted by hand from the tables (render/modes.cpp): 19 modes (15 of the lecture and its global models, the
    // three parallax modes and their shadow view), and variants applying to 7 (normalize-per-vertex) + 10
    // (no-fragment-normalize, debug views included) + 3 (srgb-normalmap) + 6 (flip-green) + 6 (ignore-
    // handedness) + 1 (no-shadows: raytrace) + 1 (ignore-normalmap: raytrace) + 1 (ambient-twice: pathtrace) + 1
    // (frozen-sequence: pathtrace) + 1 (no-offset-limit) + 2 (fixed-low-steps) + 2 (no-self-shadow) + 5
    // (unrotated-normal-frame: the two normal-map modes and three parallax modes) + 5 (renormalised-mips: the
    // same five) modes: (19 + 51) x 2 BRDFs = 140 combinations, 12 of them traced. A variant dropped from a mode
    // fails.
    EXPECT_EQ(built, 140);
    EXPECT_EQ(traced, 12);
    // Each raster combination is a pipeline of its own (x2: with and without a base-colour texture), none
    // folded into another: the defines reach the key. The traced ones build compute pipelines instead.
    EXPECT_EQ(fresh.pipelineCount(), std::size_t(2 * (built - traced)));
}

// Beyond the lecture: each specular anti-aliasing method compiles into every mode that takes it, a pipeline of its
// own (the define reaches the key), and the modes that do not take it share the plain pipeline.
TEST_F(GpuTest, EverySpecularAaMethodBuildsAPipelineWhereItApplies) {
    render::Renderer fresh(context(), compiler());
    int taking = 0;
    for (const auto& mode : render::modes()) {
        if (mode.traced) continue;
        taking += render::takesSpecularAa(mode);
        for (render::SpecularAa method : {render::SpecularAa::None, render::SpecularAa::Toksvig,
                                          render::SpecularAa::Kaplanyan}) {
            render::DrawSettings settings{mode.name, Brdf::CookTorrance, "none"};
            settings.specularAa = method;
            EXPECT_NO_THROW(fresh.preparePipeline(settings, VK_FORMAT_R8G8B8A8_SRGB, VK_SAMPLE_COUNT_1_BIT))
                << mode.name << " " << render::specularAaName(method);
        }
    }
    // normalmap-object, normalmap-tangent and the three parallax modes (17 raster modes in all).
    EXPECT_EQ(taking, 5);
    EXPECT_EQ(fresh.pipelineCount(), std::size_t(2 * (17 + 2 * taking)));
}

TEST(ShaderCompiler, ErrorsNameTheFileAndLine) {
    auto dir = outputDir("ShaderCompilerErrors");
    std::filesystem::create_directories(dir / "lib");
    std::ofstream(dir / "lib" / "uniforms.h") << "// marker\n";
    std::ofstream(dir / "lib" / "broken.glsl") << "float f() {\n  return 1.0\n}\n";
    std::ofstream(dir / "bad.frag") << "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                                       "#include \"lib/broken.glsl\"\nvoid main() {}\n";
    gpu::ShaderCompiler compiler(dir);
    try {
        compiler.compile("bad.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {});
        FAIL() << "a broken shader compiled";
    } catch (const Error& e) {
        std::string message = e.what();
        EXPECT_NE(message.find("bad.frag"), std::string::npos) << message;
        EXPECT_NE(message.find("broken.glsl:3"), std::string::npos) << message;
    }
}

TEST(ShaderCompiler, MissingShaderFolderNamesWhereItLooked) {
    try {
        gpu::findShaderDir(std::filesystem::path("/nonexistent/shaders"));
        FAIL() << "found shaders in a folder that does not exist";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/shaders"), std::string::npos) << e.what();
    }
}

TEST(ShaderCompiler, CachesCompiledModulesPerDefineSet) {
    gpu::ShaderCompiler compiler(gpu::findShaderDir(std::nullopt));
    const auto& a = compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {});
    const auto& b = compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {});
    EXPECT_EQ(&a, &b);
    compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {"BRDF_COOK_TORRANCE"});
    EXPECT_EQ(compiler.cacheSize(), 2u);
    EXPECT_GT(a.size(), 100u);
}

} // namespace wrinkle::test

namespace wrinkle::test {

// Issue 16: compiled SPIR-V on disk. A second process compiles nothing; an edit to an *included* file (or
// any file of the folder) misses the cache; a corrupt entry is recompiled, not used.
TEST(ShaderCompiler, SpirvCacheOnDiskHitsAcrossCompilersAndMissesAfterAnyEdit) {
    auto dir = outputDir("SpirvCache");
    std::filesystem::copy(sourceDir() / "shaders", dir / "shaders", std::filesystem::copy_options::recursive);
    auto cache = dir / "spirv";
    const std::vector<std::string> defines = {"HAS_BASE_TEXTURE"};
    std::vector<uint32_t> first;
    {
        gpu::ShaderCompiler compiler(dir / "shaders", cache);
        first = compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, defines);
        EXPECT_EQ(compiler.compilations(), 1);
    }
    ASSERT_EQ(filesIn(cache).size(), 1u) << "no module was stored";
    {
        gpu::ShaderCompiler compiler(dir / "shaders", cache);
        EXPECT_EQ(compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, defines), first);
        EXPECT_EQ(compiler.compilations(), 0) << "a second compiler with the same sources ran glslang";
        compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}); // other defines: another entry
        EXPECT_EQ(compiler.compilations(), 1);
    }
    std::ofstream(dir / "shaders" / "lib" / "brdf.glsl", std::ios::app) << "\n// an edit to an included file\n";
    {
        gpu::ShaderCompiler compiler(dir / "shaders", cache);
        compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, defines);
        EXPECT_EQ(compiler.compilations(), 1) << "a stale module was used after an included file changed";
    }
    for (const auto& name : filesIn(cache)) writeBytes(cache / name, "not SPIR-V at all, twenty-four bytes+");
    {
        gpu::ShaderCompiler compiler(dir / "shaders", cache);
        EXPECT_EQ(compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, defines).at(0), 0x07230203u);
        EXPECT_EQ(compiler.compilations(), 1) << "a corrupt entry was used";
    }
    // Without a cache folder nothing is kept: every compiler compiles.
    gpu::ShaderCompiler uncached(dir / "shaders");
    uncached.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, defines);
    EXPECT_EQ(uncached.compilations(), 1);
    // One compiler living through edits (the viewer before its hot reload fires): broken, then fixed. The
    // fixed module must be filed under the fixed sources, or the next process with the broken file would
    // load it and "compile" a shader that does not (seen in the viewer tests before the stamp check).
    auto frag = dir / "shaders" / "fragment.frag";
    const std::string good = readBytes(frag);
    {
        gpu::ShaderCompiler compiler(dir / "shaders", cache);
        writeBytes(frag, good + "\nthis line is not GLSL\n");
        EXPECT_THROW(compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {"A_NEW_DEFINE"}), Error);
        writeBytes(frag, good);
        compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {"A_NEW_DEFINE"});
    }
    writeBytes(frag, good + "\nthis line is not GLSL\n");
    {
        gpu::ShaderCompiler compiler(dir / "shaders", cache);
        EXPECT_THROW(compiler.compile("fragment.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {"A_NEW_DEFINE"}), Error)
            << "a broken shader met the module compiled from the fixed one";
    }
}

} // namespace wrinkle::test
