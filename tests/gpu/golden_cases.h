// The golden suite's table (tests/golden/cases.txt): one readable line per case.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace wrinkle::test {

struct GoldenCase {
    std::string name;
    double maxMean = 0.0;
    double maxAbs = 0.0;
    std::string twin; // a variant name, "mode=NAME", or "" for none
    std::vector<std::string> renderArgs;
};

// gtest prints a parameter with this (instead of its bytes) in test names and failure messages.
inline void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

std::filesystem::path goldenDir();
std::vector<GoldenCase> loadGoldenCases();

} // namespace wrinkle::test
