// Timestamp pools: GL_TIMESTAMP query objects, written with glQueryCounter when a submitted list runs.
#include <string>

#include "gl_device_impl.h"

namespace dermis::rhi::gl {

Result<QueryPoolHandle> GlDevice::createTimestampPool(uint32_t count) {
  DERMIS_TRY(checkLost());
  if (count == 0)
    return makeError(ErrorCode::InvalidArgument, MessageId::QueryPoolInvalid,
                     "createTimestampPool: count is 0");
  GlQueryPool pool;
  pool.queries.resize(count);
  pool.written.assign(count, 0);
  gl_.CreateQueries(GL_TIMESTAMP, GLsizei(count), pool.queries.data());
  return queryPools_.insert(std::move(pool));
}

void GlDevice::destroy(QueryPoolHandle handle) {
  if (handle.isNull() || lost_) return;
  GlQueryPool pool;
  if (!queryPools_.erase(handle, &pool)) return reportStale("timestamp pool", queryPools_.wasIssued(handle));
  gl_.DeleteQueries(GLsizei(pool.queries.size()), pool.queries.data());
}

Result<std::vector<uint64_t>> GlDevice::readTimestamps(QueryPoolHandle handle, uint32_t first,
                                                       uint32_t count) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(GlQueryPool * pool, findObject(*this, handle, "timestamp pool", "readTimestamps"));
  const uint64_t size = pool->queries.size();
  if (first > size || count > size - first)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdQueryOutOfRange,
                     "readTimestamps: queries [" + std::to_string(first) + ", " +
                         std::to_string(uint64_t(first) + count) + ") are outside the pool of " +
                         std::to_string(size));
  std::vector<uint64_t> nanoseconds(count);
  for (uint32_t i = 0; i < count; ++i) {
    const GLuint query = pool->queries[first + i];
    if (!pool->written[first + i])
      return makeError(
          ErrorCode::InvalidUsage, MessageId::QueryNotReady,
          "readTimestamps: query " + std::to_string(first + i) + " was never written by a submitted list");
    // Asking for availability first keeps this call from blocking; waitIdle() makes every result available.
    GLuint available = GL_FALSE;
    gl_.GetQueryObjectuiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available)
      return makeError(
          ErrorCode::InvalidUsage, MessageId::QueryNotReady,
          "readTimestamps: query " + std::to_string(first + i) + " has no result yet (call waitIdle)");
    GLuint64 value = 0;
    gl_.GetQueryObjectui64v(query, GL_QUERY_RESULT, &value);
    nanoseconds[i] = value;  // GL_TIMESTAMP counts nanoseconds
  }
  return nanoseconds;
}

}  // namespace dermis::rhi::gl
