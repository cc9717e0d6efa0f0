// The viewer's A/B split (issue 18) under Xvfb, validation on: each half of a split screenshot is, column
// for column, the headless render of its side's settings; moving the divider (and resizing the window)
// moves the boundary to where it was asked; the live mean difference the viewer prints is what
// `wrinkle compare` says of the two settings' renders.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
const std::string kView = " --scene torus --texture rivets --mode normalmap-tangent --size 240x180"
                          " --eye 0.5,1.4,2.6 --light 2,3,2 ";

Image8 columns(const Image8& image, int begin, int end) {
    Image8 crop(end - begin, image.height, image.channels);
    for (int y = 0; y < image.height; ++y)
        for (int x = begin; x < end; ++x)
            for (int c = 0; c < image.channels; ++c) crop.at(x - begin, y, c) = image.at(x, y, c);
    return crop;
}

Image8 headless(const std::filesystem::path& dir, const std::string& name, const std::string& settings) {
    auto path = dir / (name + ".png");
    auto run = runWrinkle("render" + kView + settings + " -o " + quoted(path));
    EXPECT_EQ(run.code, 0) << run.output;
    return io::readImage8(path);
}

// Columns [begin, end) of the screenshot against the same columns of a headless render.
compare::Metrics cropped(const Image8& shot, const Image8& render, int begin, int end) {
    return compare::compareImages(columns(render, begin, end), columns(shot, begin, end));
}

// `wrinkle compare A B --json`'s mean_abs (exit 1 only says it is over the default threshold).
double comparedMean(const std::filesystem::path& a, const std::filesystem::path& b) {
    auto run = runWrinkle("compare " + quoted(a) + " " + quoted(b) + " --json");
    auto at = run.output.find("\"mean_abs\": ");
    EXPECT_NE(at, std::string::npos) << run.output;
    return at == std::string::npos ? -1.0 : std::atof(run.output.c_str() + at + 12);
}

double printedDifference(const std::string& output) {
    auto at = output.rfind("mean difference ");
    return at == std::string::npos ? -1.0 : std::atof(output.c_str() + at + 16);
}
} // namespace

class ViewerSplit : public XvfbTest {};

TEST_F(ViewerSplit, HalvesAreTheHeadlessRendersAndTheDividerMovesTheBoundary) {
    auto dir = outputDir("ViewerSplit");
    ViewerProcess viewer(dir, kView);
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("split fragment")) << viewer.output();
    double live = printedDifference(viewer.output());
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "half.png").string())) << viewer.output();
    ASSERT_TRUE(viewer.command("split-at 0.25")) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "quarter.png").string())) << viewer.output();
    ASSERT_TRUE(viewer.command("split variant flip-green")) << viewer.output();
    ASSERT_TRUE(viewer.command("split-at 0.5")) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "variant.png").string())) << viewer.output();
    ASSERT_TRUE(viewer.command("quit")) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output(); // 1 on any validation message, synchronization included

    Image8 tangent = headless(dir, "tangent", ""), fragment = headless(dir, "fragment", "--mode fragment");
    Image8 flipped = headless(dir, "flipped", "--variant flip-green");
    Image8 half = io::readImage8(dir / "half.png"), quarter = io::readImage8(dir / "quarter.png");
    ASSERT_EQ(half.width, 240);
    ASSERT_EQ(quarter.width, 240);
    // Measured: every crop 0.0 mean, 0 max (the same draw code, clipped); 1/255 allows a driver's rounding.
    for (auto [shot, divider, name] : {std::tuple{&half, 120, "half"}, std::tuple{&quarter, 60, "quarter"}}) {
        auto left = cropped(*shot, tangent, 0, divider), right = cropped(*shot, fragment, divider, 240);
        EXPECT_LE(left.meanAbs, 0.05) << name << " left: " << compare::describe(left);
        EXPECT_LE(left.maxAbs, 1.0) << name << " left: " << compare::describe(left);
        EXPECT_LE(right.meanAbs, 0.05) << name << " right: " << compare::describe(right);
        EXPECT_LE(right.maxAbs, 1.0) << name << " right: " << compare::describe(right);
    }
    // The twins: the columns the divider moved over (60..120) are the fragment render after the move and
    // not before it (measured 2.68); the right half is not the left's settings (measured 6.91).
    auto moved = cropped(half, fragment, 60, 120);
    EXPECT_GT(moved.meanAbs, 0.5) << "the boundary did not move: " << compare::describe(moved);
    auto notLeft = cropped(half, tangent, 120, 240);
    std::printf("twins: moved columns %.3f, right half vs left settings %.3f\n", moved.meanAbs, notLeft.meanAbs);
    EXPECT_GT(notLeft.meanAbs, 0.5) << compare::describe(notLeft);

    Image8 variant = io::readImage8(dir / "variant.png");
    auto green = cropped(variant, flipped, 120, 240);
    EXPECT_LE(green.meanAbs, 0.05) << compare::describe(green);
    auto greenTwin = cropped(variant, tangent, 120, 240); // measured 7.21
    std::printf("flip-green half %.3f, against the unflipped render %.3f\n", green.meanAbs, greenTwin.meanAbs);
    EXPECT_GT(greenTwin.meanAbs, 0.5) << compare::describe(greenTwin);

    // The live number against `wrinkle compare` of the two whole renders (6 decimals printed by both;
    // measured 5.024236 and 5.024236).
    double expected = comparedMean(dir / "tangent.png", dir / "fragment.png");
    std::printf("live difference %.6f, compare %.6f\n", live, expected);
    EXPECT_NEAR(live, expected, 2e-6) << viewer.output();
    // The twin: the number is not what `compare` says of another pair (the left against flip-green).
    double other = comparedMean(dir / "tangent.png", dir / "flipped.png");
    EXPECT_GT(std::abs(live - other), 0.1) << "flip-green pair: " << other;
}

TEST_F(ViewerSplit, AResizeKeepsTheDividerWhereItWas) {
    auto dir = outputDir("ViewerSplitResize");
    ViewerProcess viewer(dir, kView);
    ASSERT_TRUE(viewer.command("split fragment")) << viewer.output();
    ASSERT_TRUE(viewer.command("split-at 0.25")) << viewer.output();
    ASSERT_TRUE(viewer.command("resize 320 240")) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 3")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "resized.png").string())) << viewer.output();
    ASSERT_TRUE(viewer.command("quit")) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output();
    Image8 shot = io::readImage8(dir / "resized.png");
    ASSERT_EQ(shot.width, 320) << viewer.output();
    const std::string size = " --size 320x240";
    Image8 tangent = headless(dir, "tangent", size), fragment = headless(dir, "fragment", "--mode fragment" + size);
    auto left = cropped(shot, tangent, 0, 80), right = cropped(shot, fragment, 80, 320);
    EXPECT_LE(left.meanAbs, 0.05) << compare::describe(left);
    EXPECT_LE(right.meanAbs, 0.05) << compare::describe(right);
    // The twin: had the divider kept its old pixel column (60), columns 60..80 would be the right side's.
    auto kept = cropped(shot, fragment, 60, 80); // measured 5.12
    std::printf("resized: left %.3f right %.3f, columns 60..80 against the right side %.3f\n", left.meanAbs,
                right.meanAbs, kept.meanAbs);
    EXPECT_GT(kept.meanAbs, 0.5) << compare::describe(kept);
}

} // namespace wrinkle::test
