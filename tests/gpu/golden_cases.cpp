#include "gpu/golden_cases.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wrinkle::test {

std::filesystem::path goldenDir() { return WRINKLE_GOLDEN_DIR; }

std::vector<GoldenCase> loadGoldenCases() {
    std::ifstream in(goldenDir() / "cases.txt");
    if (!in) throw std::runtime_error("cannot read " + (goldenDir() / "cases.txt").string());
    std::vector<GoldenCase> cases;
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        GoldenCase c;
        if (!(words >> c.name >> c.maxMean >> c.maxAbs >> c.twin))
            throw std::runtime_error("cases.txt:" + std::to_string(lineNumber) + ": expected name mean max twin args");
        if (c.twin == "-") c.twin.clear();
        for (std::string word; words >> word;) c.renderArgs.push_back(word);
        cases.push_back(std::move(c));
    }
    return cases;
}

} // namespace wrinkle::test
