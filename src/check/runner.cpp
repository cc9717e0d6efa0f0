#include "check/runner.h"

#include <chrono>
#include <filesystem>

#include "compare/diff_images.h"
#include "core/error.h"
#include "io/image_io.h"
#include "request/args.h"
#include "request/render_request.h"

namespace wrinkle::check {

namespace fs = std::filesystem;

const char* statusName(Status status) {
    switch (status) {
    case Status::Pass: return "pass";
    case Status::Fail: return "FAIL";
    case Status::Error: return "ERROR";
    case Status::Updated: return "updated";
    default: return "created";
    }
}

Runner::Runner(render::RenderSession& session, const Suite& suite, RunOptions options)
    : session_(session), suite_(suite), options_(options) {}

Image8 Runner::renderFlags(const RenderFlags& flags) {
    request::Args args(renderArguments(flags), request::renderSwitchNames(), request::renderOptionNames());
    request::RenderRequest r = request::parseRenderRequest(args, false, &assets_);
    return session_.render(r.scene, r.settings, r.size.x, r.size.y, r.samples);
}

namespace {
bool sameSize(const Image8& a, const Image8& b) { return a.width == b.width && a.height == b.height; }
std::string sizeText(const Image8& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }
} // namespace

void Runner::judge(const SuiteCase& c, const Image8& golden, const Image8& actual, CaseResult& result) {
    if (!sameSize(golden, actual)) {
        result.status = Status::Fail;
        result.message = "rendered " + sizeText(actual) + " but the golden is " + sizeText(golden);
        return;
    }
    ImageF flipMap = compare::flipErrorMap(golden, actual);
    result.metrics = compare::compareImages(golden, actual, {}, c.tolerances.threshold);
    result.flip = compare::flipStats(flipMap);
    result.verdict = compare::judge(c.tolerances, *result.metrics, *result.flip);
    result.status = result.verdict.pass() ? Status::Pass : Status::Fail;
    if (!result.verdict.pass()) {
        result.message.clear();
        for (const auto& v : result.verdict.violations) result.message += (result.message.empty() ? "" : ", ") + v;
    }
    if (options_.keepImages) {
        result.images->diff = compare::heatMap(golden, actual);
        result.images->flipMap = compare::flipMagma(flipMap);
    }
}

// The twin draws the feature the wrong way; if it still passes, the tolerance could not see the mistake.
void Runner::judgeTwin(const SuiteCase& c, const Image8& golden, CaseResult& result) {
    RenderFlags flags = c.render;
    for (const auto& [name, value] : *c.twin) flags[name] = value;
    Image8 wrong = renderFlags(flags);
    TwinResult twin;
    twin.label = c.twinLabel;
    if (!sameSize(golden, wrong)) { // a twin of another size cannot pass
        twin.verdict.violations.push_back("size " + sizeText(wrong) + " vs " + sizeText(golden));
    } else {
        twin.metrics = compare::compareImages(golden, wrong, {}, c.tolerances.threshold);
        twin.flip = compare::flipStats(compare::flipErrorMap(golden, wrong));
        twin.verdict = compare::judge(c.tolerances, twin.metrics, twin.flip);
    }
    if (twin.verdict.pass() && result.status != Status::Error) {
        result.status = Status::Fail;
        result.message += std::string(result.message.empty() ? "" : "; ") + "must-fail twin {" + twin.label +
                          "} passed: " + twin.verdict.worst;
    }
    result.twin = std::move(twin);
}

void Runner::update(const SuiteCase& c, const Image8& actual, CaseResult& result) {
    bool existed = fs::exists(c.golden);
    if (!c.golden.parent_path().empty()) fs::create_directories(c.golden.parent_path());
    io::writeImage(c.golden, actual);
    if (existed) {
        result.status = Status::Updated;
        result.message = "golden replaced" + (result.message.empty() ? "" : " (was: " + result.message + ")");
    } else {
        result.status = Status::Created;
        result.message = "golden created (" + sizeText(actual) + ")";
    }
}

CaseResult Runner::run(const SuiteCase& c) {
    auto start = std::chrono::steady_clock::now();
    int messagesBefore = session_.validationMessages();
    CaseResult result;
    result.name = c.name;
    result.line = c.line;
    result.golden = c.golden.string();
    result.tolerances = c.tolerances;
    if (options_.keepImages) result.images = std::make_shared<CaseImages>();
    try {
        Image8 actual = renderFlags(c.render);
        if (options_.keepImages) result.images->actual = actual;
        std::optional<Image8> golden;
        if (fs::exists(c.golden)) {
            golden = io::readImage8(c.golden);
            if (options_.keepImages) result.images->expected = *golden;
            judge(c, *golden, actual, result);
        } else {
            result.message = "missing golden " + c.golden.string() + " (wrinkle check --update writes it)";
        }
        if (options_.update && result.status != Status::Pass) {
            update(c, actual, result);
            golden = actual;
        }
        if (c.twin && golden) judgeTwin(c, *golden, result);
    } catch (const std::exception& e) { // a flag value render refuses, a texture not read, a golden not decoded
        result.status = Status::Error;
        result.message = suite_.file.string() + ":" + std::to_string(c.line) + ": case '" + c.name + "': " + e.what();
    }
    if (int messages = session_.validationMessages() - messagesBefore; messages > 0 && !result.erred()) {
        result.status = Status::Fail;
        result.message += std::string(result.message.empty() ? "" : "; ") + std::to_string(messages) +
                          " validation message(s)";
    }
    result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

} // namespace wrinkle::check
