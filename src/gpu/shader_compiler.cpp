#include "gpu/shader_compiler.h"

#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/build_info.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "core/error.h"
#include "core/timings.h"
#include "core/timings.h"

namespace wrinkle::gpu {
namespace {

std::optional<std::string> readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Resolves `#include "x"` next to the including file first, then in the shader folder and its lib/.
class Includer : public glslang::TShader::Includer {
  public:
    explicit Includer(std::filesystem::path root) : root_(std::move(root)) {}

    IncludeResult* includeLocal(const char* name, const char* includer, size_t) override {
        std::filesystem::path from = std::filesystem::path(includer).parent_path();
        for (const auto& candidate : {root_ / from / name, root_ / name, root_ / "lib" / name}) {
            if (auto text = readText(candidate)) {
                auto* owned = new std::string(std::move(*text));
                auto relative = std::filesystem::relative(candidate, root_).generic_string();
                names_.push_back(std::make_unique<std::string>(relative));
                return new IncludeResult(*names_.back(), owned->data(), owned->size(), owned);
            }
        }
        return nullptr; // glslang reports "cannot find include file" with the includer's file:line
    }
    IncludeResult* includeSystem(const char* name, const char* includer, size_t depth) override {
        return includeLocal(name, includer, depth);
    }
    void releaseInclude(IncludeResult* result) override {
        if (result == nullptr) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

  private:
    std::filesystem::path root_;
    std::vector<std::unique_ptr<std::string>> names_;
};

EShLanguage language(VkShaderStageFlagBits stage) {
    switch (stage) {
    case VK_SHADER_STAGE_VERTEX_BIT:
        return EShLangVertex;
    case VK_SHADER_STAGE_FRAGMENT_BIT:
        return EShLangFragment;
    case VK_SHADER_STAGE_COMPUTE_BIT:
        return EShLangCompute;
    default:
        throw Error("unsupported shader stage");
    }
}

void initializeGlslangOnce() {
    static std::once_flag once;
    std::call_once(once, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
}

} // namespace

ShaderCompiler::ShaderCompiler(std::filesystem::path shaderDir, std::optional<std::filesystem::path> spirvCacheDir)
    : shaderDir_(std::move(shaderDir)), disk_(std::move(spirvCacheDir)) {
    initializeGlslangOnce();
}

const std::vector<uint32_t>& ShaderCompiler::compile(const std::string& file, VkShaderStageFlagBits stage,
                                                     const std::vector<std::string>& defines) {
    std::string preamble;
    for (const auto& define : defines) {
        auto eq = define.find('=');
        preamble += "#define " + (eq == std::string::npos ? define : define.substr(0, eq) + " " + define.substr(eq + 1)) + "\n";
    }
    std::string key = file + "|" + std::to_string(int(stage)) + "|" + preamble;
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    std::string diskKey;
    if (disk_.enabled()) {
        if (std::string stamp = shaderFolderStamp(shaderDir_); stamp != folderStamp_ || folderDigest_.empty()) {
            folderStamp_ = std::move(stamp);
            folderDigest_ = shaderFolderDigest(shaderDir_);
        }
        Digest digest;
        // "v2": entries written before the stamp check (never released) may be filed under stale sources.
        for (const std::string& part : {std::string("wrinkle spirv cache v2"), std::string(glslang::GetGlslVersionString()),
                                        std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) +
                                            "." + std::to_string(GLSLANG_VERSION_PATCH),
                                        folderDigest_, key})
            digest.add(part);
        diskKey = digest.hex();
        timings::Scope timed("compile (cached)");
        if (auto stored = disk_.load(diskKey)) return cache_.emplace(key, std::move(*stored)).first->second;
    }
    timings::Scope timed("compile");
    ++compilations_;

    std::filesystem::path path = shaderDir_ / file;
    auto source = readText(path);
    if (!source) throw Error("cannot read shader " + path.string());

    EShLanguage lang = language(stage);
    glslang::TShader shader(lang);
    const char* text = source->c_str();
    const char* name = file.c_str();
    int length = int(source->size());
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 130);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    Includer includer(shaderDir_);
    auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 460, false, messages, includer))
        throw Error("shader " + file + " does not compile:\n" + shader.getInfoLog());

    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) throw Error("shader " + file + " does not link:\n" + program.getInfoLog());

    std::vector<uint32_t> spirv;
    glslang::SpvOptions options;
    options.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(lang), spirv, &options);
    // Stored only if no file changed while glslang read them: the key must describe what was compiled.
    if (!diskKey.empty() && shaderFolderStamp(shaderDir_) == folderStamp_) disk_.store(diskKey, spirv);
    return cache_.emplace(key, std::move(spirv)).first->second;
}

} // namespace wrinkle::gpu
