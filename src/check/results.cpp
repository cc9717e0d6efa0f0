#include "check/results.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"

namespace wrinkle::check {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json; // keys in the order written

Counts countOf(const std::vector<CaseResult>& cases) {
    Counts n;
    for (const auto& c : cases) {
        if (c.status == Status::Pass) ++n.passed;
        else if (c.status == Status::Fail) ++n.failed;
        else if (c.status == Status::Error) ++n.errors;
        else ++n.written;
    }
    return n;
}

int exitStatus(const Counts& counts) { return counts.errors ? 2 : counts.failed ? 1 : 0; }

std::string summaryLine(const Counts& n, int total, const std::string& where, double seconds) {
    char line[512];
    std::snprintf(line, sizeof line, "check: %d case%s, %d passed, %d failed, %d error%s%s%s in %.2f s", total,
                  total == 1 ? "" : "s", n.passed, n.failed, n.errors, n.errors == 1 ? "" : "s",
                  n.written ? (", " + std::to_string(n.written) + " golden(s) written").c_str() : "",
                  where.empty() ? "" : (" (" + where + ")").c_str(), seconds);
    return line;
}

void writeTextAtomically(const fs::path& file, const std::string& text) {
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
    io::TemporaryFile temporary(file);
    {
        std::ofstream out(temporary.path(), std::ios::binary);
        out << text;
        if (!out.flush()) throw Error(file.string() + ": cannot write");
    }
    temporary.commit();
}

namespace {

const char* jsonStatus(Status s) {
    switch (s) {
    case Status::Pass: return "pass";
    case Status::Fail: return "fail";
    case Status::Error: return "error";
    case Status::Updated: return "updated";
    default: return "created";
    }
}

// JSON has no infinity (PSNR of identical images): null.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json metricsJson(const compare::Metrics& m, const compare::FlipStats& f) {
    return {{"mean_abs", number(m.meanAbs)},   {"max_abs", number(m.maxAbs)},
            {"rmse", number(m.rmse)},          {"psnr", number(m.psnr)},
            {"ssim", number(m.ssim)},          {"over_threshold", number(m.overThreshold)},
            {"flip", number(f.mean)},          {"flip_weighted_median", number(f.weightedMedian)},
            {"flip_max", number(f.max)},       {"worst_at", {m.worstX, m.worstY}}};
}

Json caseJson(const CaseResult& c) {
    Json tolerances = Json::object();
    for (const auto& info : compare::toleranceTable())
        if (auto limit = c.tolerances.limit(info.name)) tolerances[info.name] = *limit;
    Json j = {{"name", c.name},         {"line", c.line},       {"status", jsonStatus(c.status)},
              {"ms", c.milliseconds},   {"golden", c.golden},   {"message", c.message},
              {"tolerances", tolerances}, {"worst", c.verdict.worst}, {"worst_ratio", number(c.verdict.worstRatio)}};
    if (c.metrics && c.flip) j["metrics"] = metricsJson(*c.metrics, *c.flip);
    if (c.twin)
        j["twin"] = {{"flags", c.twin->label},
                     {"passed", c.twin->verdict.pass()},
                     {"worst", c.twin->verdict.worst},
                     {"metrics", metricsJson(c.twin->metrics, c.twin->flip)}};
    return j;
}

Json countsJson(const Counts& n) {
    return {{"passed", n.passed}, {"failed", n.failed}, {"errors", n.errors}, {"written", n.written}};
}

} // namespace

void writeJson(const fs::path& file, const RunSummary& run) {
    Json cases = Json::array();
    for (const auto& c : run.cases) cases.push_back(caseJson(c));
    Json j = {{"wrinkle_check", 1},       {"suite", run.suite},
              {"shards", {run.shard}},    {"total_ms", run.totalMilliseconds},
              {"session_ms", run.sessionMilliseconds}, {"counts", countsJson(countOf(run.cases))},
              {"assets", {{"made", run.assetsMade}, {"reused", run.assetsReused}}},
              {"cases", cases}};
    writeTextAtomically(file, j.dump(1) + "\n");
}

Counts mergeJson(const fs::path& out, const std::vector<fs::path>& inputs) {
    Json merged = {{"wrinkle_check", 1}, {"suite", ""}, {"shards", Json::array()}, {"total_ms", 0.0},
                   {"cases", Json::array()}};
    Counts n;
    for (const fs::path& input : inputs) {
        std::ifstream in(input);
        if (!in) throw Error(input.string() + ": cannot read");
        Json j = Json::parse(in, nullptr, false);
        if (j.is_discarded() || !j.is_object() || !j.contains("wrinkle_check") || !j["cases"].is_array())
            throw Error(input.string() + ": not the --json output of wrinkle check");
        if (merged["suite"] == "") merged["suite"] = j["suite"];
        for (const auto& s : j["shards"]) merged["shards"].push_back(s);
        merged["total_ms"] = merged["total_ms"].get<double>() + j.value("total_ms", 0.0);
        for (const auto& c : j["cases"]) {
            std::string s = c.value("status", "error");
            (s == "pass" ? n.passed : s == "fail" ? n.failed : s == "error" ? n.errors : n.written)++;
            merged["cases"].push_back(c);
        }
    }
    auto& cases = merged["cases"];
    std::sort(cases.begin(), cases.end(), [](const Json& a, const Json& b) { return a["name"] < b["name"]; });
    merged["counts"] = countsJson(n);
    writeTextAtomically(out, merged.dump(1) + "\n");
    return n;
}

} // namespace wrinkle::check
