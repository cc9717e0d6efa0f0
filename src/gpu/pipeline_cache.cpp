#include "gpu/pipeline_cache.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <unistd.h>

#include "gpu/check.h"

namespace wrinkle::gpu {

namespace {
std::string hex(const uint8_t* bytes, std::size_t count) {
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < count; ++i) out += {digits[bytes[i] >> 4], digits[bytes[i] & 15]};
    return out;
}

uint32_t readU32(const std::string& bytes, std::size_t at) {
    uint32_t value = 0;
    std::memcpy(&value, bytes.data() + at, sizeof value);
    return value;
}
} // namespace

std::optional<std::string> pipelineCacheHeaderProblem(const std::string& bytes, const VkPhysicalDeviceProperties& device) {
    // VkPipelineCacheHeaderVersionOne: length, version, vendorID, deviceID, pipelineCacheUUID[16].
    constexpr std::size_t kHeader = 16 + VK_UUID_SIZE;
    if (bytes.size() < kHeader) return "shorter than a pipeline cache header (" + std::to_string(bytes.size()) + " bytes)";
    uint32_t length = readU32(bytes, 0);
    if (length < kHeader || length > bytes.size()) return "its header length " + std::to_string(length) + " is wrong";
    if (readU32(bytes, 4) != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) return "its header version is unknown";
    if (readU32(bytes, 8) != device.vendorID || readU32(bytes, 12) != device.deviceID)
        return "it was written for another device";
    if (std::memcmp(bytes.data() + 16, device.pipelineCacheUUID, VK_UUID_SIZE) != 0)
        return "it was written by another driver version";
    return std::nullopt;
}

std::filesystem::path PipelineCache::fileFor(const std::filesystem::path& root, const VkPhysicalDeviceProperties& device) {
    return root / ("pipelines-" + hex(device.pipelineCacheUUID, VK_UUID_SIZE) + ".bin");
}

PipelineCache::PipelineCache(const Context& context, std::optional<std::filesystem::path> file)
    : context_(context), file_(std::move(file)) {
    std::string seed;
    loadNote_ = file_ ? "none yet" : "not persisted";
    if (file_) {
        std::ifstream in(*file_, std::ios::binary);
        if (in) {
            seed.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
            if (auto problem = pipelineCacheHeaderProblem(seed, context.properties())) {
                std::fprintf(stderr, "wrinkle: warning: ignoring the pipeline cache %s: %s\n", file_->c_str(),
                             problem->c_str());
                loadNote_ = "ignored: " + *problem;
                seed.clear();
            } else {
                loadNote_ = "loaded " + std::to_string(seed.size()) + " bytes";
            }
        }
    }
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = seed.size();
    info.pInitialData = seed.empty() ? nullptr : seed.data();
    VkPipelineCache cache = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreatePipelineCache(context.device(), &info, nullptr, &cache));
    VkDevice device = context.device();
    cache_ = Handle<VkPipelineCache>(cache, [device](VkPipelineCache c) { vkDestroyPipelineCache(device, c, nullptr); });
}

PipelineCache::~PipelineCache() { save(); }

void PipelineCache::save() const {
    if (!file_ || !cache_) return;
    std::size_t size = 0;
    if (vkGetPipelineCacheData(context_.device(), cache_, &size, nullptr) != VK_SUCCESS || size == 0) return;
    std::string bytes(size, '\0');
    if (vkGetPipelineCacheData(context_.device(), cache_, &size, bytes.data()) != VK_SUCCESS) return;
    bytes.resize(size);
    // Temporary file + rename: two processes saving at once leave one whole file, never a torn one.
    std::error_code error;
    std::filesystem::create_directories(file_->parent_path(), error);
    std::filesystem::path temporary = file_->string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        if (!out) error = std::make_error_code(std::errc::io_error);
    }
    if (!error) std::filesystem::rename(temporary, *file_, error);
    if (error) {
        std::filesystem::remove(temporary, error);
        std::fprintf(stderr, "wrinkle: warning: could not save the pipeline cache %s\n", file_->c_str());
    }
}

} // namespace wrinkle::gpu
