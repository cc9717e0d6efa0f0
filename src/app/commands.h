// The wrinkle sub-commands. Each returns the process exit code: 0 success, 1 failure (the message
// already printed), and throws UsageError for exit code 2.
#pragma once

#include <string>
#include <vector>

#include "request/args.h"

namespace wrinkle::app {

// The request layer's command-line vocabulary, which every sub-command speaks.
using request::Args;
using request::joinChoices;
using request::UsageError;
using request::wantsHelp;

int runRender(const std::vector<std::string>& args);
int runHeight2Normal(const std::vector<std::string>& args);
int runNormal2Height(const std::vector<std::string>& args);
int runInspect(const std::vector<std::string>& args); // exit 2 also when MAP cannot be read
int runTangents(const std::vector<std::string>& args);
int runCompare(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runView(const std::vector<std::string>& args);
int runCheck(const std::vector<std::string>& args);

} // namespace wrinkle::app
