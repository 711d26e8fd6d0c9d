// The frame's texture-space lighting in compute (TextureLightComputePass): the TextureLight slot's first
// implementation, which serves unless RenderSettings asks for the raster pass or the device cannot run it
// (FrameFacts::computeLight), or the character's map would be too large (CharacterFacts::computeLight). Its
// light texture comes out dilated (the map's gutter, as wide as the band the dilation would fill), so the
// plan leaves the Dilation pass out and the blur and final pass read it.
//
// The character keeps the texel -> surface map (Character::texelMap), built on the CPU the first time a
// frame needs it and again only when the planned light-texture size or band changes; its GPU buffers are
// planned resources, sized from the light texture alone (the tile list for every tile, the most a map lists),
// and written when the map is (re)built or the fitter made them anew.
#include <utility>

#include "graph/frame_graph.h"
#include "passes/character.h"
#include "passes/texture_light_compute_pass.h"

namespace dermis {
namespace {

std::vector<ResourceDecl> texelMapResources(const CharacterFacts& facts) {
  const std::string& name = facts.character->name;
  const uint32_t w = facts.lightWidth, h = facts.lightHeight;
  const uint64_t indexBytes = facts.character->geometry.restMesh().indices.size() * sizeof(uint32_t);
  return {bufferResource(name + ".texel_map", rhi::BufferUsage::Storage, TexelSurfaceMap::texelBytes(w, h)),
          bufferResource(name + ".texel_map.triangles", rhi::BufferUsage::Storage, indexBytes),
          bufferResource(name + ".texel_map.tiles", rhi::BufferUsage::Storage,
                         TexelSurfaceMap::tileListBytes(w, h))};
}

class TextureLightComputeFramePass final : public TypedFramePass<std::monostate> {
 public:
  explicit TextureLightComputeFramePass(TextureLightComputePass pass) : pass_(std::move(pass)) {}
  PlannedPass slot() const override { return PlannedPass::TextureLight; }
  std::optional<std::string> declinesFor(const FrameFacts&, const CharacterFacts& facts) const override {
    if (facts.computeLight) return std::nullopt;
    return facts.computeLightDeclines;
  }

 protected:
  Status declare(const FrameFacts& frame, const CharacterFacts& facts, CharacterPlan& plan, PassSetup& setup,
                 std::monostate&) const override {
    const TextureLightPass::Features& lighting = facts.lighting;
    plan.textureLight = {lighting.shadows, lighting.forwardScatter, lighting.blurSizeMap, lighting.pcfTaps};
    if (frame.direct) {
      setup.omit(frame.directReason);
      return okStatus();
    }
    setup.resources = texelMapResources(facts);
    setup.resources.push_back(lightTextureResource(*facts.character, facts.lightWidth, facts.lightHeight));
    if (facts.reusesLightTexture)
      setup.omit(frame.reuseReason);
    else
      setup.run("texture_light.compute" + TextureLightPass::variantName(lighting).substr(
                                              std::string("dermis.texture_light").size()),
                {shaderVariant("texture_light.comp", TextureLightPass::defines(lighting))});
    return okStatus();
  }

  Status run(PassContext& context, const std::monostate&) override {
    Character& c = context.character;
    DERMIS_ASSIGN_OR_RETURN(const TexelSurfaceMapBuffers map, writtenTexelMap(context));
    const rhi::TextureHandle target = context.character.texture(".light");
    if (c.zeroedLight != target) {
      zero(context.list, target);
      // Only once the list is known to record: a dropped list cleared nothing.
      context.onCommit.push_back([&c, target] { c.zeroedLight = target; });
    }
    TextureLightPass::Inputs light;
    light.mesh = &c.geometry.mesh();
    light.modelToWorld = c.modelToWorld;
    light.lights = context.frame.lights;
    light.target = target;
    light.width = context.facts.lightWidth;
    light.height = context.facts.lightHeight;
    light.cameraPosition = context.frame.camera.position;
    light.scatterStrength = context.frame.settings.forwardScatter;
    light.shadow = context.products.shadow;
    if (context.facts.lighting.blurSizeMap) light.blurSizeMap = c.material.blurSize.get();
    DERMIS_TRY(pass_.prepare(context.device, context.shaders, TextureLightPass::featuresOf(light)));
    pass_.record(context.list, {light, map});
    return okStatus();
  }

 private:
  // The tiles the map does not list are never written: cleared once per light texture (and map), they keep
  // alpha 0, which marks empty texels for the blur.
  static void zero(rhi::CommandList& list, rhi::TextureHandle target) {
    list.transition(target, rhi::ResourceState::RenderTarget);
    rhi::RenderPassDesc clear;
    clear.colors.push_back({target, 0, rhi::LoadOp::Clear, rhi::StoreOp::Store, {0, 0, 0, 0}});
    clear.debugName = "dermis.texture_light.zero";
    list.beginRenderPass(clear);
    list.endRenderPass();
  }

  // The character's map at this frame's size and band, built if it has none such, and written into the
  // planned buffers unless they hold it.
  static Result<TexelSurfaceMapBuffers> writtenTexelMap(PassContext& context) {
    Character& c = context.character;
    const CharacterFacts& facts = context.facts;
    const uint32_t band = facts.dilatesInPlace ? facts.dilationBandTexels : 0;
    std::optional<Character::TexelMap>& cached = c.texelMap;
    if (!cached || cached->map.width != facts.lightWidth || cached->map.height != facts.lightHeight ||
        cached->band != band) {
      const RenderMesh& mesh = c.geometry.restMesh();
      cached.reset();
      DERMIS_ASSIGN_OR_RETURN(
          TexelSurfaceMap map,
          buildTexelSurfaceMap(mesh.uvs, mesh.indices, facts.lightWidth, facts.lightHeight, band));
      cached = Character::TexelMap{band, std::move(map), {}};
      c.zeroedLight = {};  // tiles the old map listed may hold light the new one leaves unlisted
    }
    TexelSurfaceMapBuffers buffers{
        context.character.buffer(".texel_map"), context.character.buffer(".texel_map.triangles"),
        context.character.buffer(".texel_map.tiles"), uint32_t(cached->map.tiles.size())};
    if (cached->written.texels != buffers.texels || cached->written.triangles != buffers.triangles ||
        cached->written.tiles != buffers.tiles) {
      cached->written = {};
      DERMIS_TRY(writeTexelSurfaceMap(context.device, cached->map, c.geometry.restMesh().indices,
                                      cached->map.tiles, buffers));
      cached->written = buffers;
    }
    return buffers;
  }

  TextureLightComputePass pass_;
};

}  // namespace

Result<std::unique_ptr<FramePass>> makeTextureLightComputeFramePass(const FramePassDeps& deps) {
  DERMIS_ASSIGN_OR_RETURN(TextureLightComputePass pass,
                          TextureLightComputePass::create(deps.device, deps.shaders));
  return std::unique_ptr<FramePass>(new TextureLightComputeFramePass(std::move(pass)));
}

}  // namespace dermis
