// The golden image suite: every case of tests/golden/cases.txt rendered and compared with its golden
// image, and its must-fail twin compared with the same golden and tolerance (it must fail). On failure the
// actual, diff and strip images and an HTML report land in <build>/test-output/golden/.
// WRINKLE_UPDATE_GOLDENS=1 (scripts/update_goldens.sh, never under ctest) writes the goldens instead.
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "app/render_request.h"
#include "compare/diff_images.h"
#include "compare/metrics.h"
#include "core/reference_renderer.h"
#include "core/srgb.h"
#include "gpu/golden_cases.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

bool updating() {
    const char* v = std::getenv("WRINKLE_UPDATE_GOLDENS");
    return v != nullptr && std::string(v) == "1";
}

// ctest sets WRINKLE_UNDER_CTEST (tests/CMakeLists.txt): an update there would make every case pass.
bool underCtest() { return std::getenv("WRINKLE_UNDER_CTEST") != nullptr; }

std::filesystem::path reportDir() {
    const char* root = std::getenv("WRINKLE_TEST_OUTPUT");
    auto dir = std::filesystem::path(root ? root : "test-output") / "golden";
    std::filesystem::create_directories(dir / "cases");
    return dir;
}

// Each failing case leaves one HTML fragment; every writer rebuilds the index from all fragments, so the
// report is whole whichever ctest process finishes last. A passing case removes its fragment.
void updateReport(const GoldenCase& c, const std::string& fragment) {
    auto dir = reportDir();
    auto piece = dir / "cases" / (c.name + ".html");
    if (fragment.empty()) {
        std::filesystem::remove(piece);
    } else {
        std::ofstream(piece) << fragment;
    }
    std::ofstream index(dir / "report.html");
    index << "<!doctype html><html><head><meta charset='utf-8'><title>wrinkle golden failures</title>"
             "<style>body{font:14px sans-serif;background:#111;color:#ddd}img{image-rendering:pixelated;"
             "width:100%}section{margin:1em 0;border-top:1px solid #444}</style></head><body>"
             "<h1>wrinkle golden suite: failing cases</h1>\n";
    int failures = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "cases")) {
        std::ifstream in(entry.path());
        index << in.rdbuf() << "\n";
        ++failures;
    }
    if (failures == 0) index << "<p>none</p>";
    index << "</body></html>\n";
}

app::RenderRequest requestFor(const std::vector<std::string>& argv) {
    app::Args args(argv, app::renderSwitchNames(), app::renderOptionNames());
    return app::parseRenderRequest(args);
}

} // namespace

class Golden : public GpuTest, public ::testing::WithParamInterface<GoldenCase> {
  protected:
    Image8 renderCase(const std::vector<std::string>& argv) {
        app::RenderRequest r = requestFor(argv);
        return render(r.scene, r.settings, r.size.x, r.size.y, r.samples);
    }
};

TEST_P(Golden, MatchesItsGoldenAndItsTwinDoesNot) {
    const GoldenCase& c = GetParam();
    auto goldenPath = goldenDir() / (c.name + ".png");
    ASSERT_FALSE(updating() && underCtest())
        << "WRINKLE_UPDATE_GOLDENS is refused under ctest (it would pass every case): run scripts/update_goldens.sh";
    Image8 actual = renderCase(c.renderArgs);
    if (updating()) {
        io::writeImage(goldenPath, actual);
        std::printf("wrote %s\n", goldenPath.string().c_str());
        return;
    }
    ASSERT_TRUE(std::filesystem::exists(goldenPath)) << "missing golden " << goldenPath
                                                     << " (scripts/update_goldens.sh makes it)";
    Image8 golden = io::readImage8(goldenPath);
    EXPECT_EQ(renderCase(c.renderArgs).pixels, actual.pixels) << c.name << ": rendered twice, not byte-identical";
    auto m = compare::compareImages(golden, actual);
    bool pass = m.meanAbs <= c.maxMean && m.maxAbs <= c.maxAbs;
    std::printf("%s: %s\n", c.name.c_str(), compare::describe(m).c_str());
    if (!pass) {
        auto dir = reportDir();
        Image8 heat = compare::heatMap(golden, actual);
        io::writeImage(dir / (c.name + "-actual.png"), actual);
        io::writeImage(dir / (c.name + "-diff.png"), heat);
        io::writeImage(dir / (c.name + "-strip.png"), compare::sideBySide(golden, actual, heat));
        updateReport(c, "<section><h2>" + c.name + "</h2><p>" + compare::describe(m) + " — tolerance mean " +
                            std::to_string(c.maxMean) + ", max " + std::to_string(c.maxAbs) +
                            "</p><p>expected | actual | diff</p><img src='" + c.name + "-strip.png'></section>");
    } else {
        updateReport(c, "");
    }
    EXPECT_TRUE(pass) << c.name << " differs from its golden: " << compare::describe(m) << "; report in "
                      << (reportDir() / "report.html");

    if (c.twin.empty()) return;
    std::vector<std::string> twinArgs = c.renderArgs;
    if (auto eq = c.twin.find('='); eq != std::string::npos) { // FLAG=VALUE: the case's flag given another value
        twinArgs.push_back("--" + c.twin.substr(0, eq));
        twinArgs.push_back(c.twin.substr(eq + 1));
    } else {
        twinArgs.push_back("--variant");
        twinArgs.push_back(c.twin);
    }
    auto t = compare::compareImages(golden, renderCase(twinArgs));
    EXPECT_FALSE(t.meanAbs <= c.maxMean && t.maxAbs <= c.maxAbs)
        << "must-fail twin '" << c.twin << "' of " << c.name << " passed: " << compare::describe(t);
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(loadGoldenCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& caseInfo) {
                             std::string name = caseInfo.param.name;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

} // namespace wrinkle::test

namespace wrinkle::test {

// A golden regenerated from broken code would pass its own case: two goldens are also held against the
// exact CPU oracle (core/reference_renderer.h), straight from the files on disk, with the case's own
// scene. The twin: the case's must-fail variant, rendered now, misses the same oracle bound.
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
    for (const Check& check : checks) {
        GoldenCase c;
        for (const auto& candidate : loadGoldenCases())
            if (candidate.name == check.name) c = candidate;
        ASSERT_EQ(c.name, check.name) << "no golden case " << check.name;
        app::RenderRequest r = requestFor(c.renderArgs);
        ReferenceView view;
        view.camera = r.scene.camera;
        view.width = r.size.x, view.height = r.size.y;
        view.light.position = r.scene.light.position;
        view.light.radiance = r.scene.light.color * r.scene.light.intensity;
        view.light.ambient = r.scene.ambient;
        view.material = r.scene.objects[0].material;
        view.brdf = r.settings.brdf;
        Image8 exact = encodeSrgb8(renderReferenceSphere(view, {}));
        Image8 golden = io::readImage8(goldenDir() / (c.name + ".png"));
        auto m = compare::compareImages(exact, golden, compare::interiorMask(exact, golden, 1));
        std::printf("%s golden vs oracle: %s\n", c.name.c_str(), compare::describe(m).c_str());
        EXPECT_GT(m.pixels, r.size.x * r.size.y / 4);
        auto within = [&](const compare::Metrics& x) {
            return x.meanAbs >= check.minMean && x.meanAbs <= check.maxMean && x.maxAbs <= check.maxAbs;
        };
        EXPECT_TRUE(within(m)) << c.name << ": " << compare::describe(m);

        std::vector<std::string> twinArgs = c.renderArgs;
        if (c.twin.rfind("mode=", 0) == 0) twinArgs.insert(twinArgs.end(), {"--mode", c.twin.substr(5)});
        else twinArgs.insert(twinArgs.end(), {"--variant", c.twin});
        app::RenderRequest t = requestFor(twinArgs);
        Image8 wrong = render(t.scene, t.settings, t.size.x, t.size.y, t.samples);
        auto twin = compare::compareImages(exact, wrong, compare::interiorMask(exact, wrong, 1));
        EXPECT_FALSE(within(twin)) << c.name << "'s twin " << c.twin << " passed the oracle: " << compare::describe(twin);
    }
}

} // namespace wrinkle::test
