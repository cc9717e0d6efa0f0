// Where a command's time goes, by phase (parse, load, decode, device, compile, pipeline, upload, draw,
// readback, encode, write): what `--timings` prints, the breakdown people ask for when a CI job is slow.
// Off by default; when off a Scope costs one relaxed load. Thread-safe: decoders on worker threads add
// their time to the same phase (a phase's time is then the sum over threads, said so in the report).
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace wrinkle::timings {

void enable(bool on);
bool enabled();

// Adds `milliseconds` to `phase` (created on first use; the report keeps first-use order).
void add(const char* phase, double milliseconds);

// Times its own lifetime into `phase`.
class Scope {
  public:
    explicit Scope(const char* phase);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    const char* phase_;
    std::chrono::steady_clock::time_point start_;
    bool on_;
};

struct Entry {
    std::string phase;
    double milliseconds = 0.0;
    long long count = 0; // how many scopes added to it
};
std::vector<Entry> report();

// "parse 0.4 ms, device 41.2 ms, compile 12.0 ms (2x), ..." — one line for stderr.
std::string describe(const std::vector<Entry>& entries);

} // namespace wrinkle::timings
