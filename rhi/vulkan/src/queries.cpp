// Timestamp pools: VK_QUERY_TYPE_TIMESTAMP pools; a list resets the queries it writes before its first
// command, and readTimestamps converts ticks to nanoseconds with the device's timestampPeriod.
#include <cmath>
#include <string>

#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {

Result<QueryPoolHandle> VulkanDevice::createTimestampPool(uint32_t count) {
  DERMIS_TRY(checkLost());
  if (count == 0)
    return makeError(ErrorCode::InvalidArgument, MessageId::QueryPoolInvalid,
                     "createTimestampPool: count is 0");
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = count;
  VulkanQueryPool pool;
  pool.count = count;
  pool.written.assign(count, 0);
  DERMIS_TRY(noteLoss(check(vkCreateQueryPool(device_, &info, allocator_, &pool.pool), "vkCreateQueryPool")));
  return queryPools_.insert(std::move(pool));
}

void VulkanDevice::destroy(QueryPoolHandle handle) {
  if (handle.isNull()) return;
  VulkanQueryPool pool;
  if (!queryPools_.erase(handle, &pool)) return reportStale("timestamp pool", queryPools_.wasIssued(handle));
  deferDestroy(
      [device = device_, allocator = allocator_, pool] { vkDestroyQueryPool(device, pool.pool, allocator); });
}

Result<std::vector<uint64_t>> VulkanDevice::readTimestamps(QueryPoolHandle handle, uint32_t first,
                                                           uint32_t count) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(VulkanQueryPool * pool,
                          findObject(*this, handle, "timestamp pool", "readTimestamps"));
  const uint64_t size = pool->count;
  if (first > size || count > size - first)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdQueryOutOfRange,
                     "readTimestamps: queries [" + std::to_string(first) + ", " +
                         std::to_string(uint64_t(first) + count) + ") are outside the pool of " +
                         std::to_string(size));
  for (uint32_t i = 0; i < count; ++i)
    if (!pool->written[first + i])
      return makeError(
          ErrorCode::InvalidUsage, MessageId::QueryNotReady,
          "readTimestamps: query " + std::to_string(first + i) + " was never written by a submitted list");
  std::vector<uint64_t> ticks(count);
  if (count == 0) return ticks;
  const VkResult result = vkGetQueryPoolResults(device_, pool->pool, first, count, count * sizeof(uint64_t),
                                                ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
  if (result == VK_NOT_READY)
    return makeError(ErrorCode::InvalidUsage, MessageId::QueryNotReady,
                     "readTimestamps: a query has no result yet (call waitIdle)");
  DERMIS_TRY(noteLoss(check(result, "vkGetQueryPoolResults")));
  for (uint64_t& value : ticks)
    value = uint64_t(std::llround(double(value) * double(limits_.timestampPeriod)));
  return ticks;
}

}  // namespace dermis::rhi::vulkan
