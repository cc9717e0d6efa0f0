#include "gpu/gpu_timer.h"

#include "core/error.h"
#include "gpu/check.h"

namespace wrinkle::gpu {

namespace {
Handle<VkQueryPool> createPool(const Context& context, VkQueryType type, uint32_t count,
                               VkQueryPipelineStatisticFlags statistics = 0) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = type;
    info.queryCount = count;
    info.pipelineStatistics = statistics;
    VkQueryPool pool = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
    VkDevice device = context.device();
    return {pool, [device](VkQueryPool p) { vkDestroyQueryPool(device, p, nullptr); }};
}
} // namespace

GpuTimer::GpuTimer(const Context& context) : context_(context) {
    const auto& limits = context.properties().limits;
    if (limits.timestampPeriod <= 0.0f || !limits.timestampComputeAndGraphics)
        throw Error(context.deviceName() + " has no timestamp queries on its graphics queue");
    periodNs_ = limits.timestampPeriod;
    timestamps_ = createPool(context, VK_QUERY_TYPE_TIMESTAMP, 2);
    if (context.pipelineStatisticsEnabled())
        statistics_ = createPool(context, VK_QUERY_TYPE_PIPELINE_STATISTICS, 1,
                                 VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT);
}

void GpuTimer::begin(VkCommandBuffer cmd) const {
    vkCmdResetQueryPool(cmd, timestamps_, 0, 2);
    if (statistics_) {
        vkCmdResetQueryPool(cmd, statistics_, 0, 1);
        vkCmdBeginQuery(cmd, statistics_, 0, 0);
    }
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);
}

void GpuTimer::end(VkCommandBuffer cmd) const {
    if (statistics_) vkCmdEndQuery(cmd, statistics_, 0);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps_, 1);
}

double GpuTimer::milliseconds() const {
    uint64_t ticks[2] = {0, 0};
    WRINKLE_VK(vkGetQueryPoolResults(context_.device(), timestamps_, 0, 2, sizeof ticks, ticks, sizeof(uint64_t),
                                     VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return double(ticks[1] - ticks[0]) * periodNs_ * 1e-6;
}

std::optional<double> GpuTimer::millisecondsIfDone() const {
    uint64_t results[4] = {0, 0, 0, 0}; // each timestamp, then its availability
    VkResult got = vkGetQueryPoolResults(context_.device(), timestamps_, 0, 2, sizeof results, results,
                                         2 * sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    if (got == VK_NOT_READY || results[1] == 0 || results[3] == 0) return std::nullopt;
    WRINKLE_VK(got);
    return double(results[2] - results[0]) * periodNs_ * 1e-6;
}

std::optional<uint64_t> GpuTimer::fragmentInvocations() const {
    if (!statistics_) return std::nullopt;
    uint64_t count = 0;
    WRINKLE_VK(vkGetQueryPoolResults(context_.device(), statistics_, 0, 1, sizeof count, &count, sizeof count,
                                     VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return count;
}

} // namespace wrinkle::gpu
