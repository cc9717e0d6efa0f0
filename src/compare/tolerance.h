// Tolerances on the metrics of compare/metrics.h and compare/flip.h, by the names `wrinkle compare` takes as
// flags and `wrinkle check` suites take as keys: one table, so both read and judge them alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compare/flip.h"
#include "compare/metrics.h"

namespace wrinkle::compare {

struct ToleranceInfo {
    const char* name;  // "max-mean", ...
    bool isMaximum;    // true: the metric must not exceed the limit; false: must not fall below it
    double lowest, highest; // the limits that make sense (a bad tolerance is outside)
    const char* help;
};
// Every tolerance, in the order they are reported.
const std::vector<ToleranceInfo>& toleranceTable();
const ToleranceInfo* findTolerance(const std::string& name);

// One limit per metric; absent = not checked.
struct Tolerances {
    std::optional<double> limits[7];
    double threshold = 1.0; // 8-bit steps a pixel must differ by to count in max-over
    bool any() const;
    std::optional<double>& operator[](const std::string& name); // throws std::out_of_range for unknown names
    std::optional<double> limit(const std::string& name) const;
    // `overrides` wins wherever it sets a limit.
    Tolerances over(const Tolerances& base) const;
};

// The value of the tolerance `name` in these results (FLIP's is its mean).
double metricValue(const std::string& name, const Metrics& pixels, const FlipStats& flip);

struct Verdict {
    std::vector<std::string> violations; // "max-mean 0.213 > 0.05", one per broken limit
    std::string worst;                   // the limit closest to breaking (or most broken): "max-abs 1 <= 2"
    double worstRatio = 0.0;             // its value / limit (limit / value for minimums); > 1 broken
    bool pass() const { return violations.empty(); }
};
Verdict judge(const Tolerances& tolerances, const Metrics& pixels, const FlipStats& flip);

} // namespace wrinkle::compare
