#include "check/html_report.h"

#include <algorithm>
#include <cstdio>

#include "check/junit.h"
#include "io/image_io.h"

namespace wrinkle::check {

namespace fs = std::filesystem;

namespace {
int severity(Status s) {
    switch (s) {
    case Status::Error: return 0;
    case Status::Fail: return 1;
    case Status::Updated:
    case Status::Created: return 2;
    default: return 3;
    }
}

std::string cssClass(Status s) {
    return s == Status::Pass ? "pass" : (s == Status::Fail || s == Status::Error) ? "fail" : "written";
}

std::string fixed(double v, int decimals) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

// One row per metric: its value, the case's limit (if any) and whether the value keeps it.
std::string metricsTable(const CaseResult& c) {
    if (!c.metrics || !c.flip) return "";
    std::string html = "<table><tr><th>metric</th><th>value</th><th>tolerance</th></tr>";
    for (const auto& info : compare::toleranceTable()) {
        double value = compare::metricValue(info.name, *c.metrics, *c.flip);
        auto limit = c.tolerances.limit(info.name);
        bool broken = limit && (info.isMaximum ? value > *limit : value < *limit);
        html += std::string("<tr") + (broken ? " class='over'" : "") + "><td>" + info.name + "</td><td>" +
                (std::isfinite(value) ? fixed(value, 4) : "inf") + "</td><td>" +
                (limit ? (info.isMaximum ? "&le; " : "&ge; ") + fixed(*limit, 4) : "") + "</td></tr>";
    }
    return html + "</table>";
}

std::string picture(const std::string& file, const char* caption) {
    return "<figure><a href='images/" + file + "'><img src='images/" + file + "' alt='" + caption +
           "'></a><figcaption>" + caption + "</figcaption></figure>";
}

std::string section(const CaseResult& c, const fs::path& dir) {
    std::string html = "<section class='" + cssClass(c.status) + "'><h2>" + xmlEscaped(c.name) + " <span>" +
                       statusName(c.status) + "</span> <small>" + fixed(c.milliseconds, 1) + " ms</small></h2>";
    if (!c.message.empty()) html += "<p class='message'>" + xmlEscaped(c.message) + "</p>";
    html += "<div class='row'>";
    if (c.images) {
        const CaseImages& images = *c.images;
        auto write = [&](const Image8& image, const std::string& suffix, const char* caption) {
            std::string file = c.name + "-" + suffix + ".png";
            io::writeImage(dir / "images" / file, image);
            html += picture(file, caption);
        };
        if (images.expected) write(*images.expected, "expected", "expected (golden)");
        if (images.actual.width > 0) write(images.actual, "actual", "actual");
        if (images.diff) write(*images.diff, "diff", "difference (yellow = 32 steps)");
        if (images.flipMap) write(*images.flipMap, "flip", "FLIP error");
    }
    html += metricsTable(c) + "</div>";
    if (c.twin)
        html += "<p>must-fail twin {" + xmlEscaped(c.twin->label) + "}: " + xmlEscaped(c.twin->verdict.worst) +
                (c.twin->verdict.pass() ? " — <b>passed, so the tolerance cannot see this mistake</b>" : " (fails, as it must)") +
                "</p>";
    html += "<p class='golden'>" + xmlEscaped(c.golden) + "</p></section>\n";
    return html;
}

constexpr const char* kStyle =
    "body{font:14px system-ui,sans-serif;background:#15171a;color:#ddd;margin:1.5em}"
    "h1{font-size:20px}h2{font-size:16px;margin:.3em 0}h2 span{padding:0 .4em;border-radius:3px}"
    ".pass h2 span{background:#1f6f3a}.fail h2 span{background:#a8322d}.written h2 span{background:#7a5c12}"
    "section{border-top:1px solid #333;padding:.6em 0}.row{display:flex;flex-wrap:wrap;gap:10px;align-items:flex-start}"
    "figure{margin:0}figcaption{font-size:12px;color:#999}img{image-rendering:pixelated;width:192px;"
    "background:#000}table{border-collapse:collapse;font-size:12px}td,th{padding:1px 8px;text-align:right}"
    "tr.over td{color:#ff7a70;font-weight:bold}.message{color:#ffb3ad}.golden{font-size:11px;color:#777}";
} // namespace

std::vector<const CaseResult*> worstFirst(const std::vector<CaseResult>& cases) {
    std::vector<const CaseResult*> order;
    for (const auto& c : cases) order.push_back(&c);
    std::stable_sort(order.begin(), order.end(), [](const CaseResult* a, const CaseResult* b) {
        if (severity(a->status) != severity(b->status)) return severity(a->status) < severity(b->status);
        return a->verdict.worstRatio > b->verdict.worstRatio;
    });
    return order;
}

void writeHtmlReport(const fs::path& dir, const RunSummary& run) {
    fs::create_directories(dir / "images");
    Counts n = countOf(run.cases);
    std::string html = "<!doctype html><html><head><meta charset='utf-8'><title>wrinkle check: " +
                       xmlEscaped(run.suite) + "</title><style>" + kStyle + "</style></head><body>";
    html += "<h1>wrinkle check: " + xmlEscaped(run.suite) + "</h1><p>" +
            xmlEscaped(summaryLine(n, int(run.cases.size()), "shard " + run.shard, run.totalMilliseconds / 1000.0)) +
            ". Worst first.</p>\n";
    for (const CaseResult* c : worstFirst(run.cases)) html += section(*c, dir);
    html += "</body></html>\n";
    writeTextAtomically(dir / "index.html", html);
}

} // namespace wrinkle::check
