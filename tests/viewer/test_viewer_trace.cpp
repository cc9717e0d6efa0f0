// The ray tracers in `wrinkle view` (Xvfb, lavapipe, validation on): the compute pass runs before the frame's
// rendering, and the path tracer's progressive sum, one sample a frame up to --samples, ends on exactly the
// bytes of the headless render with those samples.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
const std::string kScene = " --scene sphere --size 120x90 --eye 0.5,1.2,2.8 --samples 4 ";

compare::Metrics viewerAgainstRender(const std::string& name, const std::string& mode, int frames) {
    auto dir = outputDir("ViewerTrace-" + name);
    std::string out;
    int rc = runCommand("xvfb-run -a -s '-screen 0 1280x1024x24' " + wrinkleBinary().string() + " view" + kScene +
                            "--mode " + mode + " --frames " + std::to_string(frames) + " --screenshot " +
                            (dir / "viewer.png").string(),
                        &out);
    EXPECT_EQ(rc, 0) << out;
    rc = runCommand(wrinkleBinary().string() + " render" + kScene + "--mode " + mode + " -o " +
                        (dir / "render.png").string(),
                    &out);
    EXPECT_EQ(rc, 0) << out;
    return compare::compareImages(io::readImage8(dir / "render.png"), io::readImage8(dir / "viewer.png"));
}
} // namespace

class ViewerTrace : public XvfbTest {};

TEST_F(ViewerTrace, ProgressivePathTracingEndsOnTheHeadlessBytes) {
    // Six frames: four samples summed, then two frames that add none.
    auto m = viewerAgainstRender("converged", "pathtrace", 6);
    std::printf("viewer pathtrace after 6 frames vs render --samples 4: %s\n", compare::describe(m).c_str());
    EXPECT_EQ(m.maxAbs, 0.0) << compare::describe(m); // measured 0
    EXPECT_GT(m.pixels, 2000);
    // The twin: two frames are two samples, not the headless four.
    auto twin = viewerAgainstRender("early", "pathtrace", 2);
    std::printf("  twin, 2 frames: %s\n", compare::describe(twin).c_str());
    EXPECT_GT(twin.meanAbs, 0.3) << compare::describe(twin); // measured 1.0 (max 117)
}

TEST_F(ViewerTrace, RaytraceDrawsAsHeadless) {
    auto m = viewerAgainstRender("raytrace", "raytrace", 3);
    std::printf("viewer raytrace vs render: %s\n", compare::describe(m).c_str());
    EXPECT_EQ(m.maxAbs, 0.0) << compare::describe(m); // measured 0
    EXPECT_GT(m.pixels, 2000);
}

} // namespace wrinkle::test
