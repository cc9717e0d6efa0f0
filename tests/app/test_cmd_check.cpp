// `wrinkle check` as a user runs it, through the real binary: a failing case (exit 1, its JUnit failure, first
// in the report), a missing golden (exit 2; --update writes it, refused under CI), shards that cover every
// case exactly once and merge back, and bad suite files (one line naming the file, line and fault).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_env.h"

namespace wrinkle::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The user's own environment: no CI, not under ctest (both refuse --update).
CliRun check(const std::string& arguments) { return runWrinkle("check " + arguments); }
// `environment`: what `env` is given before the binary, e.g. "-u CI".
CliRun checkWith(const std::string& environment, const std::string& arguments) {
    CliRun r;
    r.code = runCommand("env " + environment + " " + quoted(wrinkleBinary()) + " check " + arguments, &r.output);
    return r;
}
CliRun checkOutsideCi(const std::string& arguments) { return checkWith("-u CI -u WRINKLE_UNDER_CTEST", arguments); }

fs::path writeSuite(const fs::path& dir, const std::string& text) {
    fs::create_directories(dir);
    std::ofstream(dir / "suite.toml") << text;
    return dir / "suite.toml";
}

// Three tiny cases, each drawn a different way; c's twin is a mistake its tolerance sees.
constexpr const char* kThreeCases = R"(# three small cases
[defaults]
render = { size = "24x24", tessellation = 8 }
tolerance = { max-mean = 0.05, max-abs = 2 }

[[case]]
name = "a-flat"
render = { mode = "flat" }

[[case]]
name = "b-fragment"
render = { mode = "fragment" }

[[case]]
name = "c-normalmap"
render = { mode = "normalmap-tangent", texture = "bricks" }
twin = { variant = "flip-green" }
)";

Json readJson(const fs::path& file) {
    std::ifstream in(file);
    return Json::parse(in);
}

} // namespace

TEST(CheckCli, AFailingCaseExitsOneWithItsJunitFailureAndComesFirstInTheReport) {
    auto dir = outputDir("CheckCliFailing");
    fs::path suite = writeSuite(dir, kThreeCases);
    CliRun made = checkOutsideCi(quoted(suite) + " --update");
    ASSERT_EQ(made.code, 0) << made.output;
    ASSERT_TRUE(fs::exists(dir / "c-normalmap.png")) << made.output;
    // With its own goldens every case passes, twins included (the twin of the failure below).
    CliRun good = check(quoted(suite) + " --junit " + quoted(dir / "good.xml"));
    ASSERT_EQ(good.code, 0) << good.output;
    EXPECT_EQ(readBytes(dir / "good.xml").find("<failure"), std::string::npos);

    // b's golden replaced by a's picture: the fragment render is far from the flat one.
    fs::copy_file(dir / "a-flat.png", dir / "b-fragment.png", fs::copy_options::overwrite_existing);
    CliRun bad = check(quoted(suite) + " --junit " + quoted(dir / "junit.xml") + " --report " +
                       quoted(dir / "report") + " --json " + quoted(dir / "results.json"));
    EXPECT_EQ(bad.code, 1) << bad.output;
    EXPECT_NE(bad.output.find("FAIL    b-fragment"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("max-mean"), std::string::npos) << "the failure names its numbers: " << bad.output;
    EXPECT_NE(bad.output.find("3 cases, 2 passed, 1 failed, 0 errors"), std::string::npos) << bad.output;

    std::string junit = readBytes(dir / "junit.xml");
    EXPECT_NE(junit.find("failures=\"1\""), std::string::npos) << junit;
    auto b = junit.find("name=\"b-fragment\"");
    ASSERT_NE(b, std::string::npos) << junit;
    EXPECT_EQ(junit.find("<failure"), junit.find("<failure", b)) << "the one failure is b's: " << junit;
    EXPECT_NE(junit.find("<failure message=\"max-mean"), std::string::npos) << junit;

    std::string html = readBytes(dir / "report/index.html");
    auto first = html.find("<section");
    ASSERT_NE(first, std::string::npos) << html;
    EXPECT_EQ(html.find("<h2>b-fragment", first), html.find("<h2>", first)) << "the failure first";
    for (const char* kind : {"expected", "actual", "diff", "flip"}) {
        std::string file = std::string("images/b-fragment-") + kind + ".png";
        EXPECT_NE(html.find("href='" + file + "'"), std::string::npos) << file;
        EXPECT_TRUE(fs::exists(dir / "report" / file)) << file;
    }
    Json results = readJson(dir / "results.json");
    EXPECT_EQ(results["counts"]["failed"], 1);
    EXPECT_EQ(results["cases"][1]["status"], "fail");
    EXPECT_GT(results["cases"][1]["metrics"]["mean_abs"].get<double>(), 0.05);
    // One sphere mesh (tessellation 8) for the three cases and the twin, the bricks maps made once: made 4
    // (mesh, bricks height, normal and albedo), reused 3 (the mesh by b, c and c's twin; the twin's maps are
    // not the case's: flip-green changes none, so they are reused too: 3 more).
    EXPECT_EQ(results["assets"]["made"], 4) << results["assets"];
    EXPECT_EQ(results["assets"]["reused"], 6) << results["assets"];
}

TEST(CheckCli, AMissingGoldenExitsTwoAndUpdateWritesItButNotUnderCi) {
    auto dir = outputDir("CheckCliMissing");
    fs::path suite = writeSuite(dir, kThreeCases);
    CliRun missing = check(quoted(suite) + " --filter '^a'");
    EXPECT_EQ(missing.code, 2) << missing.output;
    EXPECT_NE(missing.output.find("missing golden"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("1 case, 0 passed, 0 failed, 1 error"), std::string::npos) << missing.output;

    CliRun refused = runWrinkle("check " + quoted(suite) + " --update"); // ctest sets WRINKLE_UNDER_CTEST
    CliRun refusedCi = checkWith("-u WRINKLE_UNDER_CTEST CI=true", quoted(suite) + " --update");
    for (const CliRun& r : {refused, refusedCi}) {
        EXPECT_EQ(r.code, 2) << r.output;
        EXPECT_NE(r.output.find("--update refused: CI is set"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(dir / "a-flat.png")) << "nothing written when refused";

    CliRun forced = checkWith("-u WRINKLE_UNDER_CTEST CI=true", quoted(suite) + " --update --force --filter '^a'");
    EXPECT_EQ(forced.code, 0) << forced.output;
    EXPECT_NE(forced.output.find("golden created (24x24)"), std::string::npos) << forced.output;
    EXPECT_TRUE(fs::exists(dir / "a-flat.png"));
    EXPECT_EQ(check(quoted(suite) + " --filter '^a'").code, 0);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"a-flat.png", "suite.toml"})) << "no temporary files left";
}

TEST(CheckCli, ShardsCoverEveryCaseExactlyOnceAndMergeBack) {
    auto dir = outputDir("CheckCliShards");
    std::string text = "[defaults]\nrender = { size = \"8x8\", tessellation = 4, mode = \"flat\" }\n";
    std::set<std::string> all;
    for (int i = 0; i < 7; ++i) {
        std::string name = "case-" + std::to_string(i);
        all.insert(name);
        text += "\n[[case]]\nname = \"" + name + "\"\nrender = { eye = [0, 0.8, " + std::to_string(2.5 + 0.1 * i) + "] }\n";
    }
    fs::path suite = writeSuite(dir, text);
    ASSERT_EQ(checkOutsideCi(quoted(suite) + " --update").code, 0);
    std::map<std::string, int> seen;
    std::vector<std::string> parts;
    for (int shard = 1; shard <= 3; ++shard) {
        fs::path json = dir / ("shard" + std::to_string(shard) + ".json");
        CliRun r = check(quoted(suite) + " --shard " + std::to_string(shard) + "/3 --json " + quoted(json));
        ASSERT_EQ(r.code, 0) << r.output;
        Json j = readJson(json);
        EXPECT_GE(j["cases"].size(), 2u) << "7 cases over 3 shards: 3, 2, 2";
        for (const auto& c : j["cases"]) ++seen[c["name"].get<std::string>()];
        parts.push_back(quoted(json));
    }
    EXPECT_EQ(seen.size(), all.size());
    for (const auto& name : all) EXPECT_EQ(seen[name], 1) << name;

    CliRun merged = check("--merge " + quoted(dir / "all.json") + " " + parts[0] + " " + parts[1] + " " + parts[2]);
    EXPECT_EQ(merged.code, 0) << merged.output;
    Json j = readJson(dir / "all.json");
    ASSERT_EQ(j["cases"].size(), 7u);
    EXPECT_EQ(j["cases"][0]["name"], "case-0");
    EXPECT_EQ(j["shards"].size(), 3u);
    // The twin: a shard that does not exist is refused, and one shard alone does not hold every case.
    EXPECT_EQ(check(quoted(suite) + " --shard 4/3").code, 2);
    EXPECT_LT(readJson(dir / "shard1.json")["cases"].size(), 7u);
}

TEST(CheckCli, BadSuiteFilesGiveOneLineNamingTheLine) {
    struct Bad {
        std::string text;
        int line;
        std::string says;
    };
    const std::string head = "[defaults]\nrender = { size = \"8x8\" }\n\n[[case]]\nname = \"x\"\n"; // lines 1-5
    const std::vector<Bad> bad = {
        {head + "tolerence = { max-mean = 1 }\n", 6, "unknown key 'tolerence' in [[case]]"},
        {head + "render = { mode = \"flat\", sise = \"8x8\" }\n", 6, "unknown render flag 'sise'"},
        {head + "tolerance = { max-mean = -1 }\n", 6, "bad tolerance max-mean = -1"},
        {head + "tolerance = { max-flip = 2 }\n", 6, "bad tolerance max-flip = 2"},
        {head + "tolerance = { max-mean = \"low\" }\n", 6, "bad tolerance max-mean"},
        {head + "tolerance = { max-men = 1 }\n", 6, "unknown tolerance 'max-men'"},
        {head + "render = { scene = \"models/none.glb\" }\n", 6, "scene file 'models/none.glb' does not exist"},
        {head + "render = { mode = \"flat\" \n", 6, ""}, // a TOML syntax error, in toml++'s words
        {"[defualts]\n", 1, "unknown key 'defualts'"},
        {head + "\n[[case]]\nname = \"x\"\n", 7, "a second case named 'x'"},
    };
    auto dir = outputDir("CheckCliBadSuites");
    for (std::size_t i = 0; i < bad.size(); ++i) {
        fs::path suite = writeSuite(dir / std::to_string(i), bad[i].text);
        CliRun r = check(quoted(suite));
        EXPECT_EQ(r.code, 2) << r.output;
        std::string where = suite.string() + ":" + std::to_string(bad[i].line) + ": ";
        EXPECT_EQ(r.output.find("wrinkle check: " + where), 0u) << "case " << i << ": " << r.output;
        EXPECT_NE(r.output.find(bad[i].says), std::string::npos) << "case " << i << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    }
    // The twin: the first file with its key spelled right loads, and its one case runs (to a missing golden).
    fs::path fixed = writeSuite(dir / "fixed", head + "tolerance = { max-mean = 1 }\n");
    CliRun r = check(quoted(fixed));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("missing golden"), std::string::npos) << r.output;
}

} // namespace wrinkle::test
