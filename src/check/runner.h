// Runs the cases of a suite in one render session: render, compare with the golden, render the must-fail
// twin, judge both against the case's tolerances; with `update`, write the goldens that are missing or off.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "check/suite.h"
#include "compare/flip.h"
#include "compare/metrics.h"
#include "compare/tolerance.h"
#include "core/image.h"
#include "render/render_session.h"
#include "request/asset_cache.h"

namespace wrinkle::check {

enum class Status {
    Pass,
    Fail,    // over a tolerance, a twin that passed, a size change, validation messages
    Error,   // the case cannot be judged: a missing or unreadable golden, a bad flag value, a file not read
    Updated, // --update replaced a golden that was off
    Created, // --update wrote a missing golden
};
const char* statusName(Status status); // "pass", "FAIL", "ERROR", "updated", "created"

// The pictures of one case, kept for the HTML report.
struct CaseImages {
    std::optional<Image8> expected; // absent when the golden was missing or unreadable
    Image8 actual;
    std::optional<Image8> diff, flipMap; // heat map and FLIP's magma map, when both images have one size
};

struct TwinResult {
    std::string label;
    compare::Metrics metrics;
    compare::FlipStats flip;
    compare::Verdict verdict; // must not pass
};

struct CaseResult {
    std::string name;
    int line = 0;
    Status status = Status::Error;
    double milliseconds = 0.0;
    std::string golden;
    compare::Tolerances tolerances;
    std::optional<compare::Metrics> metrics;
    std::optional<compare::FlipStats> flip;
    compare::Verdict verdict;
    std::optional<TwinResult> twin;
    std::string message; // why it failed or erred, or what --update did: one line
    std::shared_ptr<CaseImages> images; // with RunOptions::keepImages
    bool failed() const { return status == Status::Fail; }
    bool erred() const { return status == Status::Error; }
};

struct RunOptions {
    bool update = false;
    bool keepImages = false; // for the report
};

class Runner {
  public:
    Runner(render::RenderSession& session, const Suite& suite, RunOptions options);
    CaseResult run(const SuiteCase& c);
    const request::AssetCache& assets() const { return assets_; }

  private:
    Image8 renderFlags(const RenderFlags& flags);
    void judge(const SuiteCase& c, const Image8& golden, const Image8& actual, CaseResult& result);
    void judgeTwin(const SuiteCase& c, const Image8& golden, CaseResult& result);
    void update(const SuiteCase& c, const Image8& actual, CaseResult& result);

    render::RenderSession& session_;
    const Suite& suite_;
    RunOptions options_;
    request::AssetCache assets_;
};

} // namespace wrinkle::check
