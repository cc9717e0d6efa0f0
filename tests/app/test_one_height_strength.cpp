// Issue 13: one quantity, one default. `height2normal --strength` and `render --height-strength` are the
// same "height of white above black, in texels" with the same default (core/height_to_normal.h
// kDefaultHeightStrength), so a map baked with the defaults and bump mapping from its height map agree.
// Before: 4 and 16, and the two renders differed by ~19/255 on average.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {

TEST(OneHeightStrength, AMapBakedWithTheDefaultsAgreesWithBumpMappingFromItsHeights) {
    auto dir = outputDir("OneHeightStrength");
    auto height = sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Displacement.jpg");
    std::string out;
    const std::string bin = wrinkleBinary().string() + " ";
    ASSERT_EQ(runCommand(bin + "height2normal " + quoted(height) + " " + quoted(dir / "normal.png"), &out), 0) << out;
    const std::string view = " --scene plane --size 192x192 --eye 0,-0.8,2.4 --light -1,1.5,2 --texture none ";
    ASSERT_EQ(runCommand(bin + "render --mode bump --height " + quoted(height) + view + "-o " + quoted(dir / "bump.png"),
                         &out),
              0)
        << out;
    ASSERT_EQ(runCommand(bin + "render --mode normalmap-tangent --normal " + quoted(dir / "normal.png") + view + "-o " +
                             quoted(dir / "baked.png"),
                         &out),
              0)
        << out;
    // The old default of render, given by hand: what a user got before.
    ASSERT_EQ(runCommand(bin + "render --mode bump --height-strength 16 --height " + quoted(height) + view + "-o " +
                             quoted(dir / "old.png"),
                         &out),
              0)
        << out;
    Image8 bump = io::readImage8(dir / "bump.png"), baked = io::readImage8(dir / "baked.png");
    auto mask = compare::interiorMask(bump, baked, 1);
    ASSERT_GT(compare::count(mask), 192 * 192 / 3);
    auto same = compare::compareImages(baked, bump, mask);
    auto twin = compare::compareImages(baked, io::readImage8(dir / "old.png"), mask);
    std::printf("defaults: %s\nold render default: %s\n", compare::describe(same).c_str(),
                compare::describe(twin).c_str());
    // Measured: 1.80 mean with the one default (the 1024-texel map minified onto 192 px: bump reads one
    // mip level, the baked map is filtered trilinearly); 9.79 with render's old default of 16.
    EXPECT_LE(same.meanAbs, 2.3) << compare::describe(same);
    EXPECT_GT(twin.meanAbs, 6.0) << compare::describe(twin);
}

} // namespace wrinkle::test
