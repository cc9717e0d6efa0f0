// `wrinkle check SUITE`: image CI for a project's own scenes. Every case of a suite rendered in one process
// (one device, one pipeline cache, meshes and textures kept across cases), compared with its golden and its
// must-fail twin; results as progress lines, JSON, JUnit XML and an HTML report.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <regex>

#include "app/commands.h"
#include "check/html_report.h"
#include "check/junit.h"
#include "check/report_sheet.h"
#include "check/results.h"
#include "check/runner.h"
#include "check/suite.h"
#include "core/error.h"
#include "io/image_io.h"
#include "request/args.h"
#include "request/gpu_session.h"

namespace wrinkle::app {

namespace {
constexpr const char* kCheckHelp = R"(usage: wrinkle check SUITE [--update [--force]] [--filter REGEX] [--shard I/N]
                     [--junit FILE] [--report DIR] [--json FILE]
       wrinkle check --merge OUT.json SHARD.json...

Renders every case of SUITE (a TOML file, see README.md "wrinkle check") in one process, compares each with
its golden image and its must-fail twin, and prints one line per case and a summary.
Exit status: 0 every case passed; 1 a case failed; 2 a suite error (a bad suite file, a missing golden
without --update, a flag value render refuses).

  --update          write missing goldens and replace those over their tolerance (atomically), printing what
                    changed; refused when the environment has CI set, unless --force
  --filter REGEX    only the cases whose name matches REGEX (ECMAScript, anywhere in the name)
  --shard I/N       only every N-th case from the I-th (1-based, in suite order): N runners split a suite
  --junit FILE      JUnit XML (one testcase per case; failures carry the metrics) for GitHub, GitLab, Jenkins
  --report DIR      DIR/index.html: expected | actual | diff | FLIP map per case, worst first, metrics beside
                    the tolerances; the images in DIR/images/ (written whether or not every case passes)
  --sheet FILE      a PNG of the report: the 6 worst cases, expected | actual | diff | FLIP map each
  --json FILE       the results as JSON; --merge concatenates the files of several shards into OUT.json
                    (its exit status is the merged cases' 0/1/2)
)";

struct Shard {
    int index = 1, count = 1;
};

Shard parseShard(const request::Args& args) {
    Shard s;
    auto text = args.get("shard");
    if (!text) return s;
    auto slash = text->find('/');
    try {
        if (slash == std::string::npos) throw std::invalid_argument("");
        std::size_t used1 = 0, used2 = 0;
        s.index = std::stoi(text->substr(0, slash), &used1);
        s.count = std::stoi(text->substr(slash + 1), &used2);
        if (used1 != slash || used2 != text->size() - slash - 1) throw std::invalid_argument("");
    } catch (const std::exception&) {
        throw request::UsageError("--shard expects I/N, got '" + *text + "'");
    }
    if (s.count < 1 || s.index < 1 || s.index > s.count)
        throw request::UsageError("--shard " + *text + ": need 1 <= I <= N");
    return s;
}

std::vector<const check::SuiteCase*> selectCases(const check::Suite& suite, const request::Args& args, Shard shard) {
    std::optional<std::regex> filter;
    if (auto f = args.get("filter")) {
        try {
            filter.emplace(*f);
        } catch (const std::regex_error& e) {
            throw request::UsageError("--filter '" + *f + "' is not a regular expression: " + e.what());
        }
    }
    std::vector<const check::SuiteCase*> matching;
    for (const auto& c : suite.cases)
        if (!filter || std::regex_search(c.name, *filter)) matching.push_back(&c);
    if (filter && matching.empty())
        throw check::SuiteError(suite.file.string() + ": no case matches --filter '" + *args.get("filter") + "'");
    // Round-robin over the filtered cases: every case in exactly one shard, shards within one case of each other.
    std::vector<const check::SuiteCase*> selected;
    for (std::size_t i = 0; i < matching.size(); ++i)
        if (int(i % std::size_t(shard.count)) == shard.index - 1) selected.push_back(matching[i]);
    return selected;
}

void printProgress(const check::CaseResult& r, std::size_t done, std::size_t total) {
    std::printf("[%zu/%zu] %-7s %-28s %-26s %7.1f ms\n", done, total, check::statusName(r.status), r.name.c_str(),
                r.verdict.worst.c_str(), r.milliseconds);
    if (!r.message.empty() && r.status != check::Status::Pass) std::printf("        %s\n", r.message.c_str());
    std::fflush(stdout);
}

bool refusedUpdate(const request::Args& args) {
    if (!args.flag("update")) {
        if (args.flag("force")) throw request::UsageError("--force only goes with --update");
        return false;
    }
    const char* ci = std::getenv("CI");
    bool underCi = (ci != nullptr && *ci != '\0') || std::getenv("WRINKLE_UNDER_CTEST") != nullptr;
    return underCi && !args.flag("force");
}

int runMerge(const request::Args& args) {
    const auto& files = args.positionals();
    if (files.size() < 2) throw request::UsageError("--merge expects OUT.json and at least one input");
    check::Counts n = check::mergeJson(files[0], {files.begin() + 1, files.end()});
    std::printf("%s; wrote %s\n",
                check::summaryLine(n, n.passed + n.failed + n.errors + n.written, "merged", 0.0).c_str(),
                files[0].c_str());
    return check::exitStatus(n);
}
} // namespace

int runCheck(const std::vector<std::string>& argv) {
    auto start = std::chrono::steady_clock::now();
    if (request::wantsHelp(argv)) {
        std::printf("%s\n%s", kCheckHelp, request::gpuOptionsHelp());
        return 0;
    }
    std::set<std::string> switches{"update", "force", "merge"}, options{"filter", "shard", "junit", "report", "json", "sheet"};
    for (const auto& s : request::gpuSwitchNames()) switches.insert(s);
    for (const auto& o : request::gpuOptionNames()) options.insert(o);
    request::Args args(argv, switches, options);
    if (args.flag("merge")) return runMerge(args);
    if (args.positionals().size() != 1) throw request::UsageError("expected one suite file (see --help)");
    if (refusedUpdate(args))
        throw request::UsageError("--update refused: CI is set, and goldens rewritten by CI pass every case "
                                  "(add --force if this is meant)");
    Shard shard = parseShard(args);
    check::RunSummary run;
    run.suite = args.positionals()[0];
    run.shard = std::to_string(shard.index) + "/" + std::to_string(shard.count);
    try {
        check::Suite suite = check::loadSuite(run.suite);
        auto selected = selectCases(suite, args, shard);
        auto sessionStart = std::chrono::steady_clock::now();
        auto session = request::openRenderSession(args);
        run.sessionMilliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sessionStart).count();
        check::RunOptions runOptions;
        runOptions.update = args.flag("update");
        runOptions.keepImages = args.has("report") || args.has("sheet");
        check::Runner runner(*session, suite, runOptions);
        for (const check::SuiteCase* c : selected) {
            run.cases.push_back(runner.run(*c));
            printProgress(run.cases.back(), run.cases.size(), selected.size());
        }
        run.assetsMade = runner.assets().misses();
        run.assetsReused = runner.assets().hits();
        run.totalMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (auto file = args.get("json")) check::writeJson(*file, run);
        if (auto file = args.get("junit")) check::writeJunit(*file, run);
        if (auto dir = args.get("report")) check::writeHtmlReport(*dir, run);
        if (auto file = args.get("sheet")) io::writeImage(*file, check::reportSheet(run));
        check::Counts counts = check::countOf(run.cases);
        std::string where = run.suite + (shard.count > 1 ? ", shard " + run.shard : "");
        std::printf("%s\n", check::summaryLine(counts, int(run.cases.size()), where, run.totalMilliseconds / 1000.0).c_str());
        int status = check::exitStatus(counts);
        return status ? status : request::validationExitStatus(*session, "check");
    } catch (const check::SuiteError& e) {
        std::fprintf(stderr, "wrinkle check: %s\n", e.what());
        return 2;
    }
}

} // namespace wrinkle::app
