// The outcome of a `wrinkle check` run, and its machine-readable form (--json): one object per run, whose
// "cases" arrays `wrinkle check --merge` concatenates across shards.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/runner.h"

namespace wrinkle::check {

struct RunSummary {
    std::string suite;     // the suite file as given
    std::string shard;     // "I/N"
    double totalMilliseconds = 0.0; // the whole process, from main
    double sessionMilliseconds = 0.0; // opening the render session (device, caches)
    int assetsMade = 0, assetsReused = 0; // meshes, textures and models: made once, then reused by later cases
    std::vector<CaseResult> cases;
};

struct Counts {
    int passed = 0, failed = 0, errors = 0, written = 0; // written: updated or created
};
Counts countOf(const std::vector<CaseResult>& cases);
// 2 when any case erred, else 1 when any failed, else 0.
int exitStatus(const Counts& counts);
std::string summaryLine(const Counts& counts, int total, const std::string& where, double seconds);

// Written atomically (a temporary file renamed over FILE).
void writeJson(const std::filesystem::path& file, const RunSummary& run);

// Reads the --json files of several runs (the shards of one suite) and writes one with every case, sorted by
// name; returns the counts of the merged cases. Throws wrinkle::Error naming a file that is not a check result.
Counts mergeJson(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs);

// Writes `text` to `file` through a temporary file and a rename.
void writeTextAtomically(const std::filesystem::path& file, const std::string& text);

} // namespace wrinkle::check
