// The caches a render leaves on disk (issue 13): the llvmpipe shader cache split by vector width (Mesa 22.3
// reuses 256-bit vertex code in a 128-bit run and overruns its heap: "corrupted double-linked list" at exit
// in most runs before the fix), and the VkPipelineCache file keyed by the device's pipelineCacheUUID.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {
// The process's own environment for the caches: a private XDG_CACHE_HOME, Mesa's default cache below it.
std::string inCache(const std::filesystem::path& cache, const std::string& prefix = "") {
    return "env -u MESA_SHADER_CACHE_DIR XDG_CACHE_HOME=" + quoted(cache) + " " + prefix + " " +
           wrinkleBinary().string() + " ";
}
} // namespace

TEST(DriverCaches, RendersAt128BitVectorsExitCleanlyAfterA256BitRunFilledMesasCache) {
    auto dir = outputDir("DriverCaches128");
    std::string out;
    const std::string scene = "render --scene torus --mode fragment --size 256x256 -o ";
    // The default width compiles the draw module's vertex code 8 lanes wide into $XDG_CACHE_HOME/mesa_shader_cache.
    ASSERT_EQ(runCommand(inCache(dir / "cache") + scene + quoted(dir / "wide.png"), &out), 0) << out;
    ASSERT_TRUE(std::filesystem::exists(dir / "cache" / "mesa_shader_cache")) << "Mesa wrote no cache here";
    // Measured before the fix: 5 of 6 such runs aborted in vkDestroyDevice. Now every one exits 0.
    const int runs = 8;
    int clean = 0;
    for (int i = 0; i < runs; ++i) {
        int rc = runCommand(inCache(dir / "cache", "LP_NATIVE_VECTOR_WIDTH=128") + scene +
                                quoted(dir / ("narrow" + std::to_string(i) + ".png")),
                            &out);
        clean += rc == 0;
        EXPECT_EQ(rc, 0) << "run " << i << ":\n" << out;
    }
    EXPECT_EQ(clean, runs);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "cache" / "wrinkle" / "mesa-lp128"))
        << "the 128-bit runs did not get a shader cache of their own";
    // Same picture at either width (measured: byte-identical at 256x256), and not two empty ones: the torus
    // covers 32568 pixels (measured), 5 % either way.
    EXPECT_EQ(io::readImage8(dir / "wide.png").pixels, io::readImage8(dir / "narrow0.png").pixels);
    EXPECT_NEAR(double(compare::count(compare::foregroundMask(io::readImage8(dir / "wide.png")))), 32568.0, 1600.0);
    // The user's own MESA_SHADER_CACHE_DIR is theirs: wrinkle does not replace it.
    ASSERT_EQ(runCommand("MESA_SHADER_CACHE_DIR=" + quoted(dir / "mine") + " XDG_CACHE_HOME=" + quoted(dir / "c2") +
                             " LP_NATIVE_VECTOR_WIDTH=128 " + wrinkleBinary().string() + " " + scene +
                             quoted(dir / "mine.png"),
                         &out),
              0)
        << out;
    EXPECT_FALSE(std::filesystem::exists(dir / "c2" / "wrinkle" / "mesa-lp128"));
}

TEST(DriverCaches, PipelineCacheIsWrittenReusedIgnoredWhenCorruptAndBypassedByNoCache) {
    auto dir = outputDir("DriverCachesPipeline");
    std::string out;
    const std::string render = "render --mode fragment --size 32x32 -o ";
    ASSERT_EQ(runCommand(inCache(dir / "cache") + render + quoted(dir / "a.png"), &out), 0) << out;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "cache" / "wrinkle"))
        if (entry.path().filename().string().rfind("pipelines-", 0) == 0) files.push_back(entry.path());
    ASSERT_EQ(files.size(), 1u) << "no pipelines-<uuid>.bin";
    EXPECT_GE(std::filesystem::file_size(files[0]), 32u) << "not even a pipeline cache header";
    EXPECT_EQ(out.find("warning"), std::string::npos) << out;

    const std::string good = readBytes(files[0]);
    writeBytes(files[0], "not a pipeline cache at all, but long enough to have a header");
    ASSERT_EQ(runCommand(inCache(dir / "cache") + render + quoted(dir / "b.png"), &out), 0) << out;
    EXPECT_NE(out.find("warning: ignoring the pipeline cache"), std::string::npos) << out;
    EXPECT_EQ(io::readImage8(dir / "a.png").pixels, io::readImage8(dir / "b.png").pixels);
    EXPECT_EQ(readBytes(files[0]), good) << "the corrupt file was not replaced by the driver's data";

    ASSERT_EQ(runCommand(inCache(dir / "fresh") + render + quoted(dir / "c.png") + " --no-cache", &out), 0) << out;
    EXPECT_FALSE(std::filesystem::exists(dir / "fresh" / "wrinkle")) << "--no-cache wrote a cache";
}

} // namespace wrinkle::test
