// The viewer's on-screen UI (issue 18) under Xvfb, validation on: with --screenshot-ui a screenshot differs
// from the headless render only inside the panel the viewer reports, and there in many pixels; the panels
// follow the UI scale (HiDPI). Without --screenshot-ui the panels are never in a screenshot: the viewer's
// other tests take theirs with the panels showing (the default) and match the headless render exactly.
#include <regex>

#include <gtest/gtest.h>

#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
const std::string kView = " --scene torus --mode normalmap-tangent --eye 0.5,1.4,2.6 --light 2,3,2 ";
const std::string kSize = "--size 480x360 ";

struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
    bool contains(int px, int py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

// "screenshot shows the UI panel at X,Y size WxH"; a zero rect when not said.
Rect reportedPanel(const std::string& output) {
    std::smatch m;
    if (!std::regex_search(output, m, std::regex(R"(UI panel at (\d+),(\d+) size (\d+)x(\d+))"))) return {};
    return {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4])};
}

struct Differences {
    long inside = 0, outside = 0;
};

// Pixels whose colour differs at all, counted inside and outside `rect` (grown by a pixel for rounding).
Differences differingPixels(const Image8& a, const Image8& b, Rect rect) {
    Differences d;
    Rect grown{rect.x - 1, rect.y - 1, rect.w + 2, rect.h + 2};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool differs = false;
            for (int c = 0; c < 3; ++c) differs |= a.at(x, y, c) != b.at(x, y, c);
            if (differs) ++(grown.contains(x, y) ? d.inside : d.outside);
        }
    return d;
}

Rect screenshotWithUi(const std::filesystem::path& dir, const std::string& extra) {
    ViewerProcess viewer(dir, kView + "--screenshot-ui " + extra);
    EXPECT_TRUE(viewer.command("frames 3")) << viewer.output();
    EXPECT_TRUE(viewer.command("screenshot " + (dir / "ui.png").string())) << viewer.output();
    EXPECT_TRUE(viewer.command("quit")) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output(); // 1 on any validation message, synchronization included
    Rect panel = reportedPanel(viewer.output());
    EXPECT_GT(panel.w, 0) << viewer.output();
    return panel;
}
} // namespace

class ViewerUi : public XvfbTest {};

TEST_F(ViewerUi, WithScreenshotUiTheShotDiffersOnlyWhereThePanelIs) {
    auto dir = outputDir("ViewerUi");
    Rect panel = screenshotWithUi(dir, kSize);
    auto run = runWrinkle("render" + kView + kSize + "-o " + quoted(dir / "render.png"));
    ASSERT_EQ(run.code, 0) << run.output;
    Image8 shot = io::readImage8(dir / "ui.png"), render = io::readImage8(dir / "render.png");
    ASSERT_EQ(shot.width, render.width);
    Differences d = differingPixels(shot, render, panel);
    std::printf("panel %d,%d %dx%d: %ld pixels differ inside, %ld outside\n", panel.x, panel.y, panel.w, panel.h,
                d.inside, d.outside);
    EXPECT_EQ(d.outside, 0);
    // Measured: 99.4 % of the panel's pixels differ (its translucent background over the scene).
    EXPECT_GT(double(d.inside), 0.9 * panel.w * panel.h);
    // The twin: the same count with the panel placed elsewhere (mirrored to the right edge) finds
    // differences outside it — the check can tell where the UI is.
    Rect mirrored{shot.width - panel.x - panel.w, panel.y, panel.w, panel.h};
    EXPECT_GT(differingPixels(shot, render, mirrored).outside, 1000);
}

TEST_F(ViewerUi, ThePanelsFollowTheUiScale) {
    auto one = outputDir("ViewerUiScale1"), two = outputDir("ViewerUiScale2");
    // A window wide enough for the larger panel (the smaller is not clamped by its edge either).
    Rect small = screenshotWithUi(one, "--size 960x400 --ui-scale 1");
    Rect large = screenshotWithUi(two, "--size 960x400 --ui-scale 2");
    std::printf("panel width at scale 1: %d, at scale 2: %d\n", small.w, large.w);
    // Text and spacing both double: the auto-sized panel is twice as wide (measured 624 / 312 = 2.00), within 10 %.
    EXPECT_NEAR(double(large.w) / small.w, 2.0, 0.2);
    EXPECT_GT(large.w, small.w * 3 / 2); // the twin of scale 1 against itself would not be
}

} // namespace wrinkle::test
