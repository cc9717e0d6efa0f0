// The wrinkle sub-commands. Each returns the process exit code: 0 success, 1 failure (the message
// already printed), and throws UsageError for exit code 2.
#pragma once

#include <string>
#include <vector>

namespace wrinkle::app {

int runRender(const std::vector<std::string>& args);
int runHeight2Normal(const std::vector<std::string>& args);
int runTangents(const std::vector<std::string>& args);
int runCompare(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runView(const std::vector<std::string>& args);

} // namespace wrinkle::app
