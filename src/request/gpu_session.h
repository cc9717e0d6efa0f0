// The render session a GPU sub-command needs, made from the common flags --device, --validation,
// --shader-dir and --no-cache.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "request/args.h"
#include "render/render_session.h"

namespace wrinkle::request {

const std::vector<std::string>& gpuOptionNames();   // device, shader-dir
const std::vector<std::string>& gpuSwitchNames();   // validation, no-cache
const char* gpuOptionsHelp();

std::unique_ptr<render::RenderSession> openRenderSession(const Args& args,
                                                         const std::vector<const char*>& instanceExtensions = {},
                                                         bool presentation = false);

// Exit status 1 with a line on stderr when validation reported anything; 0 otherwise.
int validationExitStatus(const render::RenderSession& session, const std::string& command);

} // namespace wrinkle::request
