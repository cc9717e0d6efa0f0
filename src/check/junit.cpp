#include "check/junit.h"

#include <cstdio>

namespace wrinkle::check {

std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            // XML 1.0 has no other control characters than tab and newlines.
            if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
        }
    }
    return out;
}

namespace {
std::string seconds(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", ms / 1000.0);
    return text;
}

std::string details(const CaseResult& c) {
    std::string text = "golden: " + c.golden + "\n";
    if (c.metrics) text += "metrics: " + compare::describe(*c.metrics) + "\n";
    if (c.flip) text += compare::describe(*c.flip) + "\n";
    if (!c.verdict.worst.empty()) text += "closest to its tolerance: " + c.verdict.worst + "\n";
    if (c.twin) text += "twin {" + c.twin->label + "}: " + c.twin->verdict.worst + "\n";
    return text;
}
} // namespace

std::string junitXml(const RunSummary& run) {
    Counts n = countOf(run.cases);
    std::string name = xmlEscaped(std::filesystem::path(run.suite).stem().string());
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xml += "<testsuites name=\"wrinkle check\" tests=\"" + std::to_string(run.cases.size()) + "\" failures=\"" +
           std::to_string(n.failed) + "\" errors=\"" + std::to_string(n.errors) + "\" time=\"" +
           seconds(run.totalMilliseconds) + "\">\n";
    xml += "  <testsuite name=\"" + name + "\" tests=\"" + std::to_string(run.cases.size()) + "\" failures=\"" +
           std::to_string(n.failed) + "\" errors=\"" + std::to_string(n.errors) + "\" time=\"" +
           seconds(run.totalMilliseconds) + "\">\n";
    xml += "    <properties><property name=\"suite\" value=\"" + xmlEscaped(run.suite) +
           "\"/><property name=\"shard\" value=\"" + xmlEscaped(run.shard) + "\"/></properties>\n";
    for (const CaseResult& c : run.cases) {
        xml += "    <testcase classname=\"" + name + "\" name=\"" + xmlEscaped(c.name) + "\" time=\"" +
               seconds(c.milliseconds) + "\"";
        if (c.status == Status::Fail || c.status == Status::Error) {
            const char* tag = c.status == Status::Fail ? "failure" : "error";
            xml += ">\n      <" + std::string(tag) + " message=\"" + xmlEscaped(c.message) + "\" type=\"" +
                   (c.status == Status::Fail ? "tolerance" : "suite") + "\">" + xmlEscaped(details(c)) + "</" + tag +
                   ">\n    </testcase>\n";
        } else {
            xml += ">\n      <system-out>" + xmlEscaped(details(c)) + "</system-out>\n    </testcase>\n";
        }
    }
    xml += "  </testsuite>\n</testsuites>\n";
    return xml;
}

void writeJunit(const std::filesystem::path& file, const RunSummary& run) { writeTextAtomically(file, junitXml(run)); }

} // namespace wrinkle::check
