// The frame plan on the mock RHI: for each thing a scene can leave out, the recorded stream holds exactly the
// passes (debug labels, pipelines, draws, dispatches) and allocations the plan says, and what changed since
// the last frame decides what is recorded again.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/frame_plan.h"
#include "dermis/renderer.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

using namespace rhi::mock;

constexpr uint32_t kTarget = 64;
constexpr uint32_t kLight = 128;

// What one recorded frame did.
struct Recorded {
  std::vector<std::string> passes;     // top-level pass labels ("dermis.blur"), variant suffixes cut
  std::vector<std::string> pipelines;  // names of the pipelines bound, in order
  std::vector<std::string> created;    // names of the textures and buffers created
  std::vector<std::string> destroyed;  // names of the textures and buffers destroyed
  size_t draws = 0, dispatches = 0;
  FramePlan plan;  // Renderer::plan just before recording
};

CharacterDesc headDesc(const std::string& name, uint32_t level = 1) {
  CharacterDesc desc;
  desc.name = name;
  desc.cage = makeDefaultHeadCage();
  desc.subdivision.level = level;
  desc.material = makeDefaultHeadMaterial(32);
  desc.lightTextureWidth = desc.lightTextureHeight = kLight;
  return desc;
}

// The head bound to one joint with full weight.
CharacterDesc skinnedHeadDesc(const std::string& name, uint32_t level) {
  CharacterDesc desc = headDesc(name, level);
  desc.jointCount = 1;
  desc.cage.joints.assign(desc.cage.positions.size(), glm::uvec4(0));
  desc.cage.weights.assign(desc.cage.positions.size(), glm::vec4(1, 0, 0, 0));
  return desc;
}

std::vector<Light> shadowlessLights() {
  std::vector<Light> lights = makeDefaultLights();
  for (Light& light : lights) light.castsShadows = false;
  return lights;
}

// The raster chain (texture-space lighting drawn in UV space, then dilated), whose passes these tests list;
// the compute chain's plan is tested in compute_chain_plan_mock_test.cpp.
RenderSettings rasterChain() {
  RenderSettings settings;
  settings.textureLightImplementation = RenderSettings::TextureLightImplementation::Raster;
  return settings;
}

struct PlanOnMock : ::testing::Test {
  void SetUp() override {
    device = createMockDevice();
    auto made = Renderer::create(*device);
    ASSERT_TRUE(made.ok()) << made.error().describe();
    renderer = std::move(made.value());
    color = rhi::OwnedTexture(
        *device, device
                     ->createTexture({kTarget, kTarget, 1, rhi::Format::RGBA16F,
                                      rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled, "color"})
                     .value());
    depth = rhi::OwnedTexture(*device, device
                                           ->createTexture({kTarget, kTarget, 1, rhi::Format::D32F,
                                                            rhi::TextureUsage::DepthTarget, "depth"})
                                           .value());
    camera.position = {0.0f, 0.0f, 0.6f};
    camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.01f, 100.0f);
    lights = makeDefaultLights();
  }

  CharacterId add(const CharacterDesc& desc) {
    auto id = renderer->addCharacter(desc);
    EXPECT_TRUE(id.ok()) << id.error().describe();
    if (!id.ok()) return {};
    if (desc.jointCount) {
      const glm::mat4 identity(1.0f);
      EXPECT_TRUE(renderer->setJointMatrices(id.value(), std::span(&identity, 1)).ok());
    }
    return id.value();
  }

  FrameTarget target() const {
    return {color.get(), rhi::Format::RGBA16F, depth.get(), kTarget, kTarget, true, glm::vec4(0, 0, 0, 1)};
  }

  Recorded record() {
    Recorded out;
    auto plan = renderer->plan(camera, lights, settings, target());
    EXPECT_TRUE(plan.ok()) << plan.error().describe();
    if (plan.ok()) out.plan = plan.value();
    device->clearCalls();
    auto list = device->createCommandList();
    EXPECT_TRUE(list.ok());
    auto recorded = renderer->recordFrame(*list.value(), camera, lights, settings, target());
    EXPECT_TRUE(recorded.ok()) << recorded.error().describe();
    auto submitted = device->submit(*list.value());
    EXPECT_TRUE(submitted.ok()) << (submitted.ok() ? "" : submitted.error().describe());
    EXPECT_TRUE(device->faults().empty()) << device->dumpFaults();
    for (const BeginDebugLabelCall* call : device->callsOf<BeginDebugLabelCall>())
      if (call->label.starts_with("dermis.") && !call->label.starts_with("dermis.character.") &&
          call->label.find('.', 7) == std::string::npos)
        out.passes.push_back(call->label.substr(0, call->label.find('+')));
    for (const BindPipelineCall* call : device->callsOf<BindPipelineCall>())
      out.pipelines.push_back(call->pipeline.name);
    for (const CreateTextureCall* call : device->callsOf<CreateTextureCall>())
      out.created.push_back(call->desc.debugName);
    for (const CreateBufferCall* call : device->callsOf<CreateBufferCall>())
      out.created.push_back(call->desc.debugName);
    for (const DestroyTextureCall* call : device->callsOf<DestroyTextureCall>())
      out.destroyed.push_back(call->texture.name);
    for (const DestroyBufferCall* call : device->callsOf<DestroyBufferCall>())
      out.destroyed.push_back(call->buffer.name);
    out.draws = device->count<DrawIndexedCall>() + device->count<DrawCall>();
    out.dispatches = device->count<DispatchCall>();
    return out;
  }

  // Live textures whose debug name ends in `suffix`.
  std::vector<rhi::TextureDesc> liveTextures(const std::string& suffix) const {
    std::vector<rhi::TextureDesc> out;
    for (const rhi::TextureDesc& desc : device->liveTextures())
      if (desc.debugName.ends_with(suffix)) out.push_back(desc);
    return out;
  }

  std::unique_ptr<MockDevice> device;
  std::unique_ptr<Renderer> renderer;
  rhi::OwnedTexture color, depth;
  Camera camera;
  std::vector<Light> lights;
  RenderSettings settings = rasterChain();
};

using Passes = std::vector<std::string>;
// A character re-lit; the first time (and whenever the pose, transform, size or band changed) the stretch
// map is made too, after the dilation whose seeds it reuses.
const Passes kFullFrame{"dermis.shadow", "dermis.texture_light", "dermis.dilation", "dermis.blur",
                        "dermis.final"};
const Passes kFirstFrame{"dermis.shadow",  "dermis.texture_light", "dermis.dilation",
                         "dermis.stretch", "dermis.blur",          "dermis.final"};

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST_F(PlanOnMock, FullFrameRecordsEveryPlannedPassAndAllocatesWhatThePlanLists) {
  add(headDesc("head"));
  const Recorded frame = record();
  EXPECT_EQ(frame.passes, kFirstFrame);
  ASSERT_EQ(frame.plan.characters.size(), 1u);
  const CharacterPlan& p = frame.plan.characters[0];
  for (PlannedPass pass : {PlannedPass::Shadow, PlannedPass::TextureLight, PlannedPass::Dilation,
                           PlannedPass::Stretch, PlannedPass::Blur, PlannedPass::Final})
    EXPECT_TRUE(p.runs(pass)) << plannedPassName(pass);
  EXPECT_EQ(p.pass(PlannedPass::Skinning).omittedBecause, "static mesh");
  EXPECT_EQ(frame.plan.shadowMapSize, 1024u);
  // Exactly the planned resources are created, and the live bytes match the plan's.
  for (const PlannedResource& r : p.resources)
    EXPECT_TRUE(r.name == "head.light" || contains(frame.created, r.name)) << r.name;
  EXPECT_TRUE(contains(frame.created, "dermis.shadow"));
  EXPECT_EQ(frame.created.size(), p.resources.size());  // head.light came from addCharacter, + the shadow map
  uint64_t planned = frame.plan.resourceBytes();
  uint64_t live = 0;
  for (const char* suffix : {".light", ".dilated", ".blurred", ".stretch_raw", ".stretch", "dermis.shadow"})
    for (const rhi::TextureDesc& desc : liveTextures(suffix))
      live += rhi::textureLevelBytes(desc.format, desc.width, desc.height);
  EXPECT_EQ(live + 2 * uint64_t(kLight) * kLight * 4, planned);
  EXPECT_NE(describe(frame.plan).find("+ blur [blur.poisson-disc.compute.16taps]"), std::string::npos)
      << describe(frame.plan);
}

TEST_F(PlanOnMock, SeparableKernelsPlanTheirScratchAndNameTheKernel) {
  add(headDesc("head"));
  ASSERT_EQ(record().passes, kFirstFrame);
  settings.blurKernel = BlurKernel::SeparableSumOfGaussians;
  const Recorded frame = record();
  const CharacterPlan& p = frame.plan.characters[0];
  EXPECT_EQ(p.pass(PlannedPass::Blur).variant, "blur.separable-sum-of-gaussians.7taps");
  EXPECT_EQ(p.blurTaps, 7u);
  EXPECT_GT(p.blurFinestMmPerTexel, 0.0);
  EXPECT_GE(p.dilationBandTexels, 2u);
  EXPECT_TRUE(contains(frame.plan.shaderVariants, "gaussian_blur.comp[DERMIS_GAUSSIAN_LAST 1]"))
      << describe(frame.plan);
  // The scratch is created as planned, and freed when the kernel goes back to the Poisson disc.
  for (const char* suffix : {".gaussian_horizontal", ".gaussian_step", ".gaussian_sum"}) {
    const std::string name = std::string("head") + suffix;
    EXPECT_TRUE(contains(frame.created, name)) << name;
    bool planned = false;
    for (const PlannedResource& r : p.resources) planned = planned || r.name == name;
    EXPECT_TRUE(planned) << name;
  }
  settings.blurKernel = BlurKernel::PoissonDisc;
  const Recorded back = record();
  EXPECT_EQ(back.destroyed.size(), 3u);
  EXPECT_TRUE(liveTextures(".gaussian_sum").empty());
}

TEST_F(PlanOnMock, NoShadowCastingLightAllocatesNoShadowMapAndCompilesTheTestOut) {
  add(headDesc("head"));
  lights = shadowlessLights();
  const Recorded frame = record();
  EXPECT_EQ(frame.passes, (Passes{"dermis.texture_light", "dermis.dilation", "dermis.stretch", "dermis.blur",
                                  "dermis.final"}));
  EXPECT_FALSE(contains(frame.created, "dermis.shadow"));
  EXPECT_TRUE(liveTextures("dermis.shadow").empty());
  EXPECT_EQ(frame.plan.shadowMapSize, 0u);
  EXPECT_TRUE(frame.plan.sharedResources.empty());
  const CharacterPlan& p = frame.plan.characters[0];
  EXPECT_EQ(p.pass(PlannedPass::Shadow).omittedBecause, "no light casts shadows");
  EXPECT_FALSE(p.textureLight.shadows);
  for (const std::string& pipeline : frame.pipelines)
    EXPECT_EQ(pipeline.find("shadows"), std::string::npos) << pipeline;
  for (const std::string& variant : frame.plan.shaderVariants)
    EXPECT_EQ(variant.find("DERMIS_SHADOWS"), std::string::npos) << variant;
}

TEST_F(PlanOnMock, TurningShadowsOffFreesTheShadowMap) {
  add(headDesc("head"));
  ASSERT_EQ(record().passes, kFirstFrame);
  settings.shadows = false;
  const Recorded frame = record();
  EXPECT_TRUE(contains(frame.destroyed, "dermis.shadow"));
  EXPECT_EQ(frame.destroyed.size(), 1u);  // nothing else was reallocated
  EXPECT_TRUE(liveTextures("dermis.shadow").empty());
  EXPECT_EQ(frame.passes, (Passes{"dermis.texture_light", "dermis.dilation", "dermis.blur", "dermis.final"}));
}

TEST_F(PlanOnMock, SubsurfaceOffLightsInTheFinalPassWithNoLightTextureDilationOrBlur) {
  const CharacterId id = add(headDesc("head"));
  ASSERT_EQ(record().passes, kFirstFrame);
  {
    settings = rasterChain();
    settings.blur = false;
    const Recorded frame = record();
    // The shadow map stays: the final pass tests against it.
    EXPECT_EQ(frame.passes, (Passes{"dermis.shadow", "dermis.final"}));
    EXPECT_EQ(frame.dispatches, 0u);
    EXPECT_EQ(frame.draws, 2u);  // shadow and final
    EXPECT_TRUE(contains(frame.pipelines, "dermis.final+direct"));
    const CharacterPlan& p = frame.plan.characters[0];
    EXPECT_TRUE(p.final.directLighting);
    EXPECT_TRUE(p.final.shadows);
    EXPECT_TRUE(p.resources.empty());
    EXPECT_EQ(p.lightWidth, 0u);
    EXPECT_TRUE(liveTextures("head.light").empty());
    EXPECT_TRUE(liveTextures("head.dilated").empty());
    EXPECT_TRUE(liveTextures("head.blurred").empty());
    EXPECT_FALSE(renderer->lightTexture(id).ok());
    EXPECT_FALSE(renderer->debugTexture(id, DebugView::LightTexture).ok());
  }
  // Subsurface back on: the textures come back at their size, the stretch map with them.
  settings = rasterChain();
  const Recorded frame = record();
  EXPECT_EQ(frame.passes, kFirstFrame);
  EXPECT_EQ(liveTextures("head.light").size(), 1u);
  EXPECT_TRUE(renderer->lightTexture(id).ok());
}

TEST_F(PlanOnMock, TextureSpacePathWithoutBlurKeepsLightTextureAndDilationOnly) {
  add(headDesc("head"));
  settings.blur = false;
  settings.directLightingWithoutBlur = false;
  const Recorded frame = record();
  EXPECT_EQ(frame.passes,
            (Passes{"dermis.shadow", "dermis.texture_light", "dermis.dilation", "dermis.final"}));
  EXPECT_TRUE(liveTextures("head.blurred").empty());
  EXPECT_FALSE(frame.plan.characters[0].final.directLighting);
}

TEST_F(PlanOnMock, NoSpecularAndNoNormalMapCompileTheirCodeOut) {
  CharacterDesc desc = headDesc("head");
  desc.material.normal = {};
  add(desc);
  Recorded frame = record();
  EXPECT_TRUE(frame.plan.characters[0].final.specular);
  EXPECT_FALSE(frame.plan.characters[0].final.normalMap);
  EXPECT_TRUE(contains(frame.plan.shaderVariants, "final.frag[DERMIS_SPECULAR 1]")) << describe(frame.plan);
  settings.specular = false;
  frame = record();
  EXPECT_FALSE(frame.plan.characters[0].final.specular);
  EXPECT_TRUE(contains(frame.plan.shaderVariants, "final.frag"));
  // The final pass binds only the light texture and the base colour.
  size_t finalBinds = 0;
  bool inFinal = false;
  for (const RecordedCall& call : device->calls()) {
    if (const auto* begin = std::get_if<BeginRenderPassCall>(&call))
      inFinal = begin->desc.debugName == "dermis.final";
    if (inFinal && std::holds_alternative<BindTextureCall>(call)) ++finalBinds;
  }
  EXPECT_EQ(finalBinds, 2u);
}

TEST_F(PlanOnMock, ShaderVariantsAreBuiltOnFirstUseAndCached) {
  add(headDesc("head"));
  settings.reuseUnchangedLighting = false;
  record();
  auto compiled = [&] {
    return device->count<CreateShaderCall>() + device->count<CreateGraphicsPipelineCall>() +
           device->count<CreateComputePipelineCall>();
  };
  record();
  EXPECT_EQ(compiled(), 0u) << "the same frame again compiles nothing";
  settings.shadows = false;
  record();
  EXPECT_GT(compiled(), 0u) << "the shadowless variants are new";
  settings.shadows = true;
  record();
  EXPECT_EQ(compiled(), 0u) << "switching back reuses the cached variants";
}

TEST_F(PlanOnMock, StaticSceneRecordsOnlyTheFinalPassOnItsSecondFrame) {
  const CharacterId id = add(headDesc("head"));
  ASSERT_EQ(record().passes, kFirstFrame);
  const Recorded second = record();
  EXPECT_EQ(second.passes, (Passes{"dermis.final"}));
  EXPECT_EQ(second.draws, 1u);
  EXPECT_EQ(second.dispatches, 0u);
  EXPECT_TRUE(second.created.empty());
  EXPECT_TRUE(second.destroyed.empty());
  EXPECT_TRUE(second.plan.characters[0].reusesLightTexture);
  // A light change invalidates it.
  lights[0].intensity *= 2.0f;
  EXPECT_EQ(record().passes, kFullFrame);
  // So does a transform, even to the same matrix (the host said it moved).
  ASSERT_TRUE(renderer->setTransform(id, glm::mat4(1.0f)).ok());
  EXPECT_EQ(record().passes, kFullFrame);
  // And a host can switch reuse off.
  settings.reuseUnchangedLighting = false;
  EXPECT_EQ(record().passes, kFullFrame);
}

TEST_F(PlanOnMock, AFailedFrameLeavesNothingMarkedReusable) {
  add(headDesc("a"));
  add(headDesc("b"));
  ASSERT_EQ(record().passes.size(), 2 * kFirstFrame.size());
  // A separable kernel needs three scratch textures per character. The fourth allocation failing lets a's
  // whole chain record (its light texture overwritten by the list) and fails the frame at b's scratch; the
  // host drops that list.
  RenderSettings bad = settings;
  bad.blurKernel = BlurKernel::SeparableGaussian;  // so both characters must re-light
  FaultInjection faults;
  faults.failAllocation = 4;
  device->setFaultInjection(faults);
  device->clearCalls();
  auto list = device->createCommandList();
  ASSERT_TRUE(list.ok());
  ASSERT_FALSE(renderer->recordFrame(*list.value(), camera, lights, bad, target()).ok());
  std::vector<std::string> labels;
  for (const BeginDebugLabelCall* call : device->callsOf<BeginDebugLabelCall>())
    labels.push_back(call->label);
  ASSERT_TRUE(contains(labels, "dermis.character.b"))
      << "the frame must fail after a's chain recorded, else it covers no more than a failed allocation";
  device->setFaultInjection({});
  // Neither may claim the dropped list's results: a recorded over its light texture, b had given its up.
  Passes expected = kFullFrame;
  expected.insert(expected.end(), kFullFrame.begin(), kFullFrame.end());
  EXPECT_EQ(record().passes, expected);
}

TEST_F(PlanOnMock, CameraMoveInvalidatesTheLightTextureOnlyWithForwardScatter) {
  add(headDesc("head"));
  ASSERT_EQ(record().passes, kFirstFrame);
  camera.position.x += 0.1f;
  EXPECT_EQ(record().passes, (Passes{"dermis.final"}));
  settings.forwardScatter = 0.5f;
  EXPECT_EQ(record().passes, kFullFrame);  // the setting changed
  EXPECT_EQ(record().passes, (Passes{"dermis.final"}));
  camera.position.x += 0.1f;
  EXPECT_EQ(record().passes, kFullFrame);
}

TEST_F(PlanOnMock, SkinnedCharacterSkinsOnlyWhenPosedAndRefinesOnlyAboveLevelZero) {
  const CharacterId level0 = add(skinnedHeadDesc("level0", 0));
  const CharacterId level1 = add(skinnedHeadDesc("level1", 1));
  Recorded frame = record();
  ASSERT_EQ(frame.plan.characters.size(), 2u);
  EXPECT_TRUE(frame.plan.characters[0].runs(PlannedPass::Skinning));
  EXPECT_FALSE(frame.plan.characters[0].runs(PlannedPass::Refine));
  EXPECT_EQ(frame.plan.characters[0].pass(PlannedPass::Refine).omittedBecause,
            "refinement level 0: no stencil tables");
  EXPECT_TRUE(frame.plan.characters[1].runs(PlannedPass::Refine));
  EXPECT_TRUE(contains(frame.pipelines, "dermis.skinning.comp"));
  // Dispatches: skinning (level 0), skinning + refine (level 1), dilation and blur of both.
  const size_t chain = frame.dispatches;
  frame = record();
  EXPECT_EQ(frame.passes, (Passes{"dermis.final", "dermis.final"}));
  EXPECT_EQ(frame.dispatches, 0u);
  // A new pose on one re-skins and re-lights that one only (and remakes its stretch map).
  const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.01f, 0.0f));
  ASSERT_TRUE(renderer->setJointMatrices(level1, std::span(&moved, 1)).ok());
  frame = record();
  EXPECT_EQ(frame.passes, (Passes{"dermis.final", "dermis.skinning", "dermis.refine", "dermis.shadow",
                                  "dermis.texture_light", "dermis.dilation", "dermis.stretch", "dermis.blur",
                                  "dermis.final"}));
  EXPECT_LT(frame.dispatches, chain);
  (void)level0;
}

TEST_F(PlanOnMock, CharactersShareOneShadowMapRenderedAndReadInTurn) {
  for (const char* name : {"a", "b", "c"}) {
    CharacterDesc desc = headDesc(name);
    add(desc);
  }
  const Recorded frame = record();
  Passes expected;
  for (int i = 0; i < 3; ++i) expected.insert(expected.end(), kFirstFrame.begin(), kFirstFrame.end());
  EXPECT_EQ(frame.passes, expected);
  EXPECT_EQ(liveTextures("dermis.shadow").size(), 1u);
  EXPECT_EQ(std::count(frame.created.begin(), frame.created.end(), "dermis.shadow"), 1);
  EXPECT_EQ(frame.plan.sharedResources.size(), 1u);
}

TEST_F(PlanOnMock, LightTextureSizeFollowsScreenCoverageWithinTheHostsBounds) {
  CharacterDesc desc = headDesc("head");
  desc.lightTextureWidth = desc.lightTextureHeight = 1024;
  desc.minLightTextureExtent = 32;
  desc.lightTexelsPerPixel = 2.0f;
  add(desc);
  auto extentAt = [&](float distance) {
    camera.position = {0.0f, 0.0f, distance};
    camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    const Recorded frame = record();
    EXPECT_EQ(liveTextures("head.light").size(), 1u);
    EXPECT_EQ(liveTextures("head.light")[0].width, frame.plan.characters[0].lightWidth);
    return frame;
  };
  // Close (the camera inside the bounding sphere): the largest size.
  Recorded frame = extentAt(0.05f);
  EXPECT_EQ(frame.plan.characters[0].lightWidth, 1024u);
  const double finestAtLargest = frame.plan.characters[0].blurFinestMmPerTexel;
  // Far: a few pixels; the host's minimum.
  frame = extentAt(40.0f);
  EXPECT_EQ(frame.plan.characters[0].lightWidth, 32u);
  EXPECT_TRUE(contains(frame.created, "head.light"));
  EXPECT_TRUE(contains(frame.destroyed, "head.light"));
  // In between: 2 texels per pixel of the projected diameter, rounded up to a power-of-two division.
  const float distance = 1.0f;
  frame = extentAt(distance);
  const CharacterPlan& p = frame.plan.characters[0];
  const float wanted = 2.0f * p.screenDiameterPixels;
  const uint32_t size = p.lightWidth;
  EXPECT_GE(float(size), wanted);
  EXPECT_LT(float(size) / 2.0f, wanted);
  EXPECT_LT(size, 1024u);
  EXPECT_GT(size, 64u);
  // The blur is sized in mm: the texels it is sized by grow as the texture shrinks.
  EXPECT_NEAR(p.blurFinestMmPerTexel, finestAtLargest * 1024.0 / size,
              1e-9 * finestAtLargest * 1024.0 / size);
  // The projected diameter goes as 1 / distance. Backing off until the wanted size is 10% below the next
  // smaller one keeps the size (nothing reallocated); 30% below, it shrinks.
  frame = extentAt(distance * wanted / (0.9f * float(size) / 2.0f));
  EXPECT_EQ(frame.plan.characters[0].lightWidth, size)
      << 2.0f * frame.plan.characters[0].screenDiameterPixels;
  EXPECT_TRUE(frame.created.empty());
  EXPECT_TRUE(frame.destroyed.empty());
  frame = extentAt(distance * wanted / (0.7f * float(size) / 2.0f));
  EXPECT_EQ(frame.plan.characters[0].lightWidth, size / 2);
  // And coming back closer grows it as soon as the smaller one is too small.
  frame = extentAt(distance * wanted / (1.02f * float(size) / 2.0f));
  EXPECT_EQ(frame.plan.characters[0].lightWidth, size);
}

TEST_F(PlanOnMock, DescribeListsPassesReasonsResourcesAndVariants) {
  add(headDesc("head"));
  settings.blur = false;
  lights = shadowlessLights();
  const Recorded frame = record();
  const std::string text = describe(frame.plan);
  for (const char* expected :
       {"character 'head'", "lit directly in the final pass", "- shadow: no light casts shadows",
        "- blur: blur off (RenderSettings::blur)", "- texture_light: subsurface off",
        "+ final [final+specular+normal_map+direct]", "shared resources: none",
        "final.frag[DERMIS_SPECULAR 1,DERMIS_NORMAL_MAP 1,DERMIS_DIRECT_LIGHT 1]",
        "planned resource memory: 0.00 MiB"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
}

TEST_F(PlanOnMock, EachBlurKernelsEntryServesItsKernelWithItsShadersAndScratch) {
  add(headDesc("head"));
  struct Case {
    BlurKernel kernel;
    const char* variant;
    const char* shader;
    bool scratch;
  };
  for (const Case& c :
       {Case{BlurKernel::PoissonDisc, "blur.poisson-disc.compute.16taps", "blur.comp", false},
        Case{BlurKernel::SeparableSumOfGaussians, "blur.separable-sum-of-gaussians.7taps",
             "gaussian_blur.comp", true},
        Case{BlurKernel::SeparableGaussian, "blur.separable-gaussian.7taps", "gaussian_blur.comp", true}}) {
    settings.blurKernel = c.kernel;
    const Recorded frame = record();
    const CharacterPlan& p = frame.plan.characters[0];
    EXPECT_EQ(p.pass(PlannedPass::Blur).variant, c.variant);
    EXPECT_EQ(p.blurKernel, c.kernel);
    EXPECT_TRUE(contains(frame.plan.shaderVariants, c.shader)) << describe(frame.plan);
    bool scratch = false;
    for (const PlannedResource& r : p.resources) scratch = scratch || r.name == "head.gaussian_sum";
    EXPECT_EQ(scratch, c.scratch) << c.variant;
    EXPECT_EQ(liveTextures(".gaussian_sum").size(), c.scratch ? 1u : 0u) << c.variant;
  }
}

TEST_F(PlanOnMock, BlurOffLeavesTheBlurOutWhicheverKernelIsSelected) {
  add(headDesc("head"));
  settings.blur = false;
  for (BlurKernel kernel : {BlurKernel::PoissonDisc, BlurKernel::SeparableSumOfGaussians,
                            BlurKernel::SeparableGaussian, BlurKernel(kBlurKernelCount)}) {
    settings.blurKernel = kernel;
    auto plan = renderer->plan(camera, lights, settings, target());
    ASSERT_TRUE(plan.ok()) << plan.error().describe();
    const CharacterPlan& p = plan.value().characters[0];
    EXPECT_FALSE(p.runs(PlannedPass::Blur));
    EXPECT_EQ(p.pass(PlannedPass::Blur).omittedBecause, "blur off (RenderSettings::blur)");
    EXPECT_EQ(p.blurKernel, kernel);
    EXPECT_EQ(p.blurTaps, 0u);
  }
}

TEST_F(PlanOnMock, AMissingCharacterOrPoseHasItsOwnMessageId) {
  const CharacterId absent{12345};
  const Status moved = renderer->setTransform(absent, glm::mat4(1.0f));
  ASSERT_FALSE(moved.ok());
  EXPECT_EQ(moved.error().id, uint32_t(MessageId::RendererNoCharacter));
  auto unposed = renderer->addCharacter(skinnedHeadDesc("unposed", 0));
  ASSERT_TRUE(unposed.ok()) << unposed.error().describe();
  auto plan = renderer->plan(camera, lights, settings, target());
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().id, uint32_t(MessageId::RendererNoPose));
  const glm::mat4 notFinite(std::numeric_limits<float>::infinity());
  const Status posed = renderer->setJointMatrices(unposed.value(), std::span(&notFinite, 1));
  ASSERT_FALSE(posed.ok());
  EXPECT_EQ(posed.error().id, uint32_t(MessageId::RendererCharacter));
}

}  // namespace
}  // namespace dermis
