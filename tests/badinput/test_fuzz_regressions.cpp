// Every input the fuzzers (tests/fuzz, scripts/fuzz.sh) ever found, run through the same fuzz target in the
// normal suite and under ASan (label `badinput`): each must give the answer pinned in
// tests/fuzz/regressions/outcomes.txt (read, or refused with the pinned words), and nothing may crash or break a
// target's promises (a broken promise aborts the test binary). The targets themselves are checked first: each
// must read a valid file and refuse a broken one, or it would pass every input by refusing it.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "fuzz/fuzz_targets.h"
#include "support/test_env.h"

namespace wrinkle::fuzz {
namespace {

namespace fs = std::filesystem;

std::string run(Target target, const std::string& bytes) {
    return target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::string pair(const std::string& a, const std::string& b) {
    const std::uint32_t n = std::uint32_t(a.size());
    return std::string(reinterpret_cast<const char*>(&n), 4) + a + b;
}

TEST(FuzzTargets, ReadValidFilesAndRefuseBrokenOnes) {
    const fs::path data = test::sourceDir() / "tests/io/data";
    const std::string rgb8 = test::readBytes(data / "rgb8.png"), jpeg = test::readBytes(data / "restart.jpg");
    EXPECT_EQ(run(pngTarget, rgb8), "");
    EXPECT_EQ(run(pngTarget, test::readBytes(data / "palette_trns.png")), "");
    EXPECT_EQ(run(pngTarget, test::readBytes(data / "interlaced.png")), "");
    EXPECT_NE(run(pngTarget, rgb8.substr(0, rgb8.size() / 2)).find("truncated"), std::string::npos);
    EXPECT_EQ(run(jpegTarget, jpeg), "");
    EXPECT_NE(run(jpegTarget, test::readBytes(data / "corrupt.jpg")).find("corrupt"), std::string::npos);
    EXPECT_EQ(run(heightMapTarget, test::readBytes(data / "rgb16.png")), "");
    EXPECT_EQ(run(heightMapTarget, test::readBytes(data / "grey.jpg")), "");
    EXPECT_EQ(run(compareTarget, pair(rgb8, jpeg)), ""); // both 48x32
    EXPECT_EQ(run(compareTarget, pair(rgb8, test::readBytes(data / "grey_alpha.png"))),
              "both images need RGB channels");
    const std::string model = test::readBytes(test::sharedAsset("mikktspace_reference/fan_apex_mikktspace.glb"));
    EXPECT_EQ(run(gltfTarget, model), "");
    EXPECT_EQ(run(tangentsTarget, model), "");
    EXPECT_NE(run(gltfTarget, "{\"asset\": {\"version\": \"1.0\"}}").find("only glTF 2.x"), std::string::npos);
}

struct Outcome {
    std::string target, file, answer; // answer: "loads" or "refused <words of the message>"
};

std::vector<Outcome> pinnedOutcomes(const fs::path& list) {
    std::ifstream in(list);
    EXPECT_TRUE(in) << "cannot read " << list;
    std::vector<Outcome> outcomes;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string name, answer;
        fields >> name;
        std::getline(fields >> std::ws, answer);
        const std::size_t slash = name.find('/');
        EXPECT_NE(slash, std::string::npos) << line;
        if (slash != std::string::npos) outcomes.push_back({name.substr(0, slash), name.substr(slash + 1), answer});
    }
    return outcomes;
}

TEST(FuzzRegressions, EveryStoredFindingGivesItsPinnedAnswer) {
    const fs::path root = test::sourceDir() / "tests/fuzz/regressions";
    std::map<std::string, Target> targets;
    for (const NamedTarget& t : allTargets()) targets[t.name] = t.run;
    const std::vector<Outcome> outcomes = pinnedOutcomes(root / "outcomes.txt");
    std::map<std::string, int> stored, loads, refused;
    for (const auto& folder : fs::directory_iterator(root)) {
        if (!folder.is_directory()) continue;
        ASSERT_TRUE(targets.count(folder.path().filename().string())) << "no fuzz target for " << folder.path();
        stored[folder.path().filename().string()] =
            int(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
    }
    int total = 0;
    for (const Outcome& o : outcomes) {
        ASSERT_TRUE(targets.count(o.target)) << o.target;
        const fs::path path = root / o.target / o.file;
        ASSERT_TRUE(fs::exists(path)) << "outcomes.txt lists " << path << ", which is missing";
        const std::string answer = run(targets[o.target], test::readBytes(path));
        if (o.answer == "loads") {
            EXPECT_EQ(answer, "") << o.target << "/" << o.file;
            loads[o.target] += 1;
        } else {
            ASSERT_EQ(o.answer.rfind("refused ", 0), 0u) << "answer must be 'loads' or 'refused WORDS': " << o.answer;
            EXPECT_NE(answer.find(o.answer.substr(8)), std::string::npos)
                << o.target << "/" << o.file << " was answered: '" << answer << "'";
            refused[o.target] += 1;
        }
        ++total;
    }
    for (const auto& [target, count] : stored) {
        EXPECT_EQ(loads[target] + refused[target], count) << "every file in " << target << "/ needs a line";
        std::printf("[ fuzz     ] %s: %d stored finding(s), %d read, %d refused as pinned\n", target.c_str(), count,
                    loads[target], refused[target]);
    }
    EXPECT_GT(total, 0) << "no stored findings: the list or the folder went missing";
}

} // namespace
} // namespace wrinkle::fuzz
