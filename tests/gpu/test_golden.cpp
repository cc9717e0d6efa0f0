// The golden image suite itself (tests/golden/suite.toml) runs through `wrinkle check` as the ctest test
// golden_suite (tests/CMakeLists.txt). Here, what check does not: every case rendered twice is byte-identical,
// and two goldens are held against the exact CPU oracle, so that a golden regenerated from broken code cannot
// pass its own case unnoticed.
#include <gtest/gtest.h>

#include "check/suite.h"
#include "compare/metrics.h"
#include "core/reference_renderer.h"
#include "core/srgb.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "request/render_request.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

check::Suite goldenSuite() { return check::loadSuite(std::filesystem::path(WRINKLE_GOLDEN_DIR) / "suite.toml"); }

request::RenderRequest requestFor(const check::RenderFlags& flags) {
    request::Args args(check::renderArguments(flags), request::renderSwitchNames(), request::renderOptionNames());
    return request::parseRenderRequest(args);
}

const check::SuiteCase& caseNamed(const check::Suite& suite, const std::string& name) {
    for (const auto& c : suite.cases)
        if (c.name == name) return c;
    throw std::runtime_error("no golden case " + name);
}

} // namespace

// The suite's tolerances assume a deterministic renderer: one render differing from the next would make
// goldens flaky. The twin: two cases drawn with different flags differ (the comparison can see a change).
TEST_F(GpuTest, EveryGoldenCaseRendersByteIdenticalTwice) {
    check::Suite suite = goldenSuite();
    ASSERT_EQ(suite.cases.size(), 18u);
    std::vector<uint8_t> previous;
    for (const auto& c : suite.cases) {
        request::RenderRequest r = requestFor(c.render);
        Image8 first = render(r.scene, r.settings, r.size.x, r.size.y, r.samples);
        Image8 second = render(r.scene, r.settings, r.size.x, r.size.y, r.samples);
        EXPECT_EQ(first.pixels, second.pixels) << c.name << ": rendered twice, not byte-identical";
        EXPECT_NE(first.pixels, previous) << c.name << " draws the same bytes as the case before it";
        previous = first.pixels;
    }
}

// Two goldens, straight from the files on disk, against the exact CPU oracle (core/reference_renderer.h) with
// the case's own scene. The twin: the case's must-fail twin, rendered now, misses the same oracle bound.
TEST_F(GpuTest, TwoGoldensAgreeWithTheExactCpuOracle) {
    struct Check {
        std::string name;
        double minMean, maxMean; // the measured value with a margin each side
        double maxAbs;
    };
    // Measured: sphere-fragment-bp 0.068 mean, max 1 (rounding); sphere-vertex-bp-t12 5.96 mean, max 122
    // (per-vertex lighting on 12 rings, the lecture's "inaccurate": between the oracle curve's 7.7 at 8 rings
    // and 2.8 at 16) — a golden regenerated with per-fragment lighting would be too close, hence a floor.
    const std::vector<Check> checks = {{"sphere-fragment-bp", 0.0, 0.12, 1.0},
                                       {"sphere-vertex-bp-t12", 5.0, 7.0, 140.0}};
    check::Suite suite = goldenSuite();
    for (const Check& check : checks) {
        const check::SuiteCase& c = caseNamed(suite, check.name);
        ASSERT_TRUE(c.twin) << c.name << " has no twin";
        request::RenderRequest r = requestFor(c.render);
        ReferenceView view;
        view.camera = r.scene.camera;
        view.width = r.size.x, view.height = r.size.y;
        view.light.position = r.scene.light.position;
        view.light.radiance = r.scene.light.color * r.scene.light.intensity;
        view.light.ambient = r.scene.ambient;
        view.material = r.scene.objects[0].material;
        view.brdf = r.settings.brdf;
        Image8 exact = encodeSrgb8(renderReferenceSphere(view, {}));
        Image8 golden = io::readImage8(c.golden);
        auto m = compare::compareImages(exact, golden, compare::interiorMask(exact, golden, 1));
        std::printf("%s golden vs oracle: %s\n", c.name.c_str(), compare::describe(m).c_str());
        EXPECT_GT(m.pixels, r.size.x * r.size.y / 4);
        auto within = [&](const compare::Metrics& x) {
            return x.meanAbs >= check.minMean && x.meanAbs <= check.maxMean && x.maxAbs <= check.maxAbs;
        };
        EXPECT_TRUE(within(m)) << c.name << ": " << compare::describe(m);

        check::RenderFlags twinFlags = c.render;
        for (const auto& [name, value] : *c.twin) twinFlags[name] = value;
        request::RenderRequest t = requestFor(twinFlags);
        Image8 wrong = render(t.scene, t.settings, t.size.x, t.size.y, t.samples);
        auto twin = compare::compareImages(exact, wrong, compare::interiorMask(exact, wrong, 1));
        EXPECT_FALSE(within(twin)) << c.name << "'s twin " << c.twinLabel << " passed the oracle: " << compare::describe(twin);
    }
}

} // namespace wrinkle::test
