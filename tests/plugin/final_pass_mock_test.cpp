// The final pass's recorded stream on the mock RHI, which validates states and bindings like a debug layer:
// the y flip follows DeviceInfo::originTopLeft, the key light follows castsShadows, each config binds exactly
// the maps its shader declares, and the targets end in their documented states.
#include <cstring>

#include <gtest/gtest.h>

#include "dermis/rhi/mock/mock_device.h"
#include "gpu/gpu_material.h"
#include "gpu/gpu_types.h"
#include "passes/final_pass.h"

namespace dermis {
namespace {

struct Recorded {
  gpu::FinalUniforms uniforms{};
  std::vector<uint32_t> textureBindings;
  std::string faults;
  rhi::ResourceState color = rhi::ResourceState::Undefined, depth = rhi::ResourceState::Undefined;
};

// One quad, one material with every map, drawn once with `config` on a mock device reporting `originTopLeft`.
Recorded record(bool originTopLeft, const FinalPass::Config& config, std::vector<Light> lights) {
  rhi::mock::MockDeviceDesc desc;
  desc.info.originTopLeft = originTopLeft;
  rhi::mock::MockDevice device(desc);
  ShaderCache shaders(device);
  RenderMesh quad;
  quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.normals.assign(4, glm::vec3(0, 0, 1));
  quad.tangents.assign(4, glm::vec4(1, 0, 0, 1));
  quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  Material material;
  material.specular = {1, 1, {glm::u8vec2(200, 100)}};
  material.normal.vectors = {1, 1, {glm::vec3(0, 0, 1)}};
  material.normal.green = NormalGreen::MinusV;
  auto mesh = GpuMesh::upload(device, quad, "quad");
  auto gpu = GpuMaterial::upload(device, material);
  auto pass = FinalPass::create(device, shaders, config);
  auto light = device.createTexture({4, 4, 1, rhi::Format::RGBA16F, rhi::TextureUsage::Sampled, "light"});
  auto color = device.createTexture(
      {8, 8, 1, FinalPass::colorFormat(config.output), rhi::TextureUsage::RenderTarget, "color"});
  auto depth =
      device.createTexture({8, 8, 1, FinalPass::kDepthFormat, rhi::TextureUsage::DepthTarget, "depth"});
  auto list = device.createCommandList();
  EXPECT_TRUE(mesh.ok() && gpu.ok() && pass.ok() && light.ok() && color.ok() && depth.ok() && list.ok())
      << device.dumpFaults();
  if (!mesh.ok() || !gpu.ok() || !pass.ok() || !light.ok() || !color.ok() || !depth.ok() || !list.ok())
    return {};

  FinalPass::Inputs inputs;
  inputs.mesh = &mesh.value();
  inputs.material = &gpu.value();
  inputs.lights = lights;
  inputs.blurredLight = light.value();
  inputs.colorTarget = color.value();
  inputs.depthTarget = depth.value();
  inputs.width = inputs.height = 8;
  device.clearCalls();
  pass->record(*list.value(), inputs);
  EXPECT_TRUE(device.submit(*list.value()).ok()) << device.dumpFaults();

  Recorded out;
  out.faults = device.dumpFaults();
  for (const auto* push : device.callsOf<rhi::mock::PushUniformsCall>())
    if (push->data.size() == sizeof(gpu::FinalUniforms))
      std::memcpy(&out.uniforms, push->data.data(), sizeof(out.uniforms));
  for (const auto* bind : device.callsOf<rhi::mock::BindTextureCall>())
    out.textureBindings.push_back(bind->binding);
  out.color = device.state(color.value());
  out.depth = device.state(depth.value());
  return out;
}

std::vector<Light> lightsWithKeySecond() {
  std::vector<Light> lights(3);
  lights[1].castsShadows = true;
  lights[2].castsShadows = true;  // only the first that casts shadows is the key light
  return lights;
}

TEST(FinalPassMock, FlipsClipYOnlyForTopLeftOrigins) {
  const Recorded gl = record(false, {}, lightsWithKeySecond());
  const Recorded topLeft = record(true, {}, lightsWithKeySecond());
  EXPECT_EQ(gl.faults, "");
  EXPECT_EQ(topLeft.faults, "");
  EXPECT_EQ(gl.uniforms.lightInfo.z, 1);
  EXPECT_EQ(topLeft.uniforms.lightInfo.z, -1);
}

TEST(FinalPassMock, PushesLightsMaterialAndKeyLight) {
  const Recorded r = record(false, {}, lightsWithKeySecond());
  EXPECT_EQ(r.uniforms.lightInfo.x, 3);
  EXPECT_EQ(r.uniforms.lightInfo.y, 1);
  EXPECT_EQ(r.uniforms.specular.x, kDefaultSpecularIntensity);
  EXPECT_EQ(r.uniforms.specular.y, kDefaultSpecularExponent);
  EXPECT_EQ(r.uniforms.specular.w, -1.0f);  // green along -v
  EXPECT_EQ(record(false, {}, std::vector<Light>(2)).uniforms.lightInfo.y, -1);
}

TEST(FinalPassMock, BindsWhatEachConfigDeclaresAndLeavesDocumentedStates) {
  FinalPass::Config full;
  FinalPass::Config noNormalMap;
  noNormalMap.normalMap = false;
  FinalPass::Config diffuseOnly;
  diffuseOnly.specular = false;  // takes the normal map out too
  FinalPass::Config toneMapped;
  toneMapped.output = FinalPass::Output::ToneMappedSrgb;
  for (const auto& [config, bindings] : {std::pair{full, std::vector<uint32_t>{1, 2, 3, 4}},
                                         std::pair{noNormalMap, std::vector<uint32_t>{1, 2, 3}},
                                         std::pair{diffuseOnly, std::vector<uint32_t>{1, 2}},
                                         std::pair{toneMapped, std::vector<uint32_t>{1, 2, 3, 4}}}) {
    const Recorded r = record(false, config, lightsWithKeySecond());
    EXPECT_EQ(r.faults, "");
    EXPECT_EQ(r.textureBindings, bindings);
    EXPECT_EQ(r.color, rhi::ResourceState::ShaderRead);
    EXPECT_EQ(r.depth, rhi::ResourceState::DepthWrite);
  }
}

}  // namespace
}  // namespace dermis
