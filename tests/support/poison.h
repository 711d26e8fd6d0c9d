// Fills a render target with a recognisable poison value, so a test can tell texels a pass never wrote.
#pragma once

#include <gtest/gtest.h>

#include "dermis/rhi/device.h"

namespace dermis::test {

inline void poisonTexture(rhi::Device& device, rhi::TextureHandle texture, float value,
                          rhi::ResourceState leaveIn = rhi::ResourceState::ShaderRead) {
  auto list = device.createCommandList();
  ASSERT_TRUE(list.ok()) << list.error().describe();
  rhi::CommandList& cmd = *list.value();
  cmd.transition(texture, rhi::ResourceState::RenderTarget);
  rhi::RenderPassDesc pass;
  pass.colors.push_back({texture, 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {value, value, value, value}});
  pass.debugName = "test.poison";
  cmd.beginRenderPass(pass);
  cmd.endRenderPass();
  cmd.transition(texture, leaveIn);
  auto submitted = device.submit(cmd);
  ASSERT_TRUE(submitted.ok()) << submitted.error().describe();
}

}  // namespace dermis::test
