// `--timings` (issue 16): every command prints where its time went, phase by phase, on request only.
#include <gtest/gtest.h>

#include "support/test_env.h"

namespace wrinkle::test {

TEST(Timings, EveryCommandPrintsItsPhasesOnRequestAndOnlyThen) {
    auto dir = outputDir("Timings");
    const std::string bin = wrinkleBinary().string() + " ";
    std::string out;
    ASSERT_EQ(runCommand(bin + "render --size 32x32 --no-cache --timings -o " + quoted(dir / "a.png"), &out), 0) << out;
    for (const char* phase : {"wrinkle render: timings:", "device ", "compile ", "pipeline ", "draw ", "readback ",
                              "encode+write ", "total "})
        EXPECT_NE(out.find(phase), std::string::npos) << "no '" << phase << "' in: " << out;
    ASSERT_EQ(runCommand(bin + "compare " + quoted(dir / "a.png") + " " + quoted(dir / "a.png") + " --timings", &out), 0)
        << out;
    EXPECT_NE(out.find("wrinkle compare: timings: decode "), std::string::npos) << out;
    ASSERT_EQ(runCommand(bin + "height2normal " + quoted(dir / "a.png") + " " + quoted(dir / "n.png") + " --timings", &out),
              0)
        << out;
    EXPECT_NE(out.find("wrinkle height2normal: timings: decode "), std::string::npos) << out;
    // The twin: the same render without the flag prints no timings.
    ASSERT_EQ(runCommand(bin + "render --size 32x32 -o " + quoted(dir / "b.png"), &out), 0) << out;
    EXPECT_EQ(out.find("timings"), std::string::npos) << out;
}

} // namespace wrinkle::test
