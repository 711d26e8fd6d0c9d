// HandlePool's generation wrap-around. It takes 2^32 destroy/create cycles of one slot (about 10 s), so it
// runs under the "slow" label rather than with the unit tests.
#include <cstdint>

#include <gtest/gtest.h>

#include "dermis/rhi/detail/handle_pool.h"

namespace dermis::rhi {
namespace {

TEST(HandlePool, GenerationWrapSkipsTheNullGeneration) {
  detail::HandlePool<TextureHandle, int> pool;
  TextureHandle h = pool.insert(0);
  const TextureHandle first = h;
  for (uint64_t i = 0; i < (uint64_t(1) << 32) - 1; ++i) {
    pool.erase(h);
    h = pool.insert(0);
  }
  // Generations 1 .. 2^32-1 were used; the next is 1 again, never 0 (null).
  EXPECT_EQ(h.generation, 1u);
  EXPECT_FALSE(h.isNull());
  EXPECT_NE(pool.get(h), nullptr);
  EXPECT_EQ(h, first);
}

}  // namespace
}  // namespace dermis::rhi
