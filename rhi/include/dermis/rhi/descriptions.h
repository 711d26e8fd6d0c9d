// Plain descriptions of the objects a Device creates. Every field has a usable default.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "dermis/rhi/format.h"
#include "dermis/rhi/handles.h"

namespace dermis::rhi {

template <class E>
constexpr E operator|(E a, E b) requires std::is_enum_v<E> && requires {
  E::FlagsTag;
}
{ return E(std::underlying_type_t<E>(a) | std::underlying_type_t<E>(b)); }
template <class E>
constexpr bool hasFlag(E set, E flag) {
  return (std::underlying_type_t<E>(set) & std::underlying_type_t<E>(flag)) != 0;
}

// ---- buffers --------------------------------------------------------------------------------------------

enum class BufferUsage : uint32_t {
  None = 0,
  Vertex = 1 << 0,
  Index = 1 << 1,
  Uniform = 1 << 2,
  Storage = 1 << 3,
  CopySrc = 1 << 4,
  CopyDst = 1 << 5,
  Readback = 1 << 6,  // host-readable after the GPU wrote it (Device::readBuffer)
  FlagsTag = 0,
};

struct BufferDesc {
  uint64_t size = 0;
  BufferUsage usage = BufferUsage::None;
  std::string debugName;
};

// ---- textures -------------------------------------------------------------------------------------------

enum class TextureUsage : uint32_t {
  None = 0,
  Sampled = 1 << 0,
  Storage = 1 << 1,
  RenderTarget = 1 << 2,
  DepthTarget = 1 << 3,
  CopySrc = 1 << 4,
  CopyDst = 1 << 5,
  FlagsTag = 0,
};

struct TextureDesc {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t mipLevels = 1;
  Format format = Format::Undefined;
  TextureUsage usage = TextureUsage::Sampled;
  std::string debugName;
};

// ---- samplers -------------------------------------------------------------------------------------------

enum class Filter : uint8_t { Nearest, Linear };
enum class AddressMode : uint8_t { Repeat, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class CompareOp : uint8_t { Never, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, Always };
enum class BorderColor : uint8_t { TransparentBlack, OpaqueBlack, OpaqueWhite };

struct SamplerDesc {
  Filter minFilter = Filter::Linear;
  Filter magFilter = Filter::Linear;
  Filter mipFilter = Filter::Linear;
  AddressMode addressU = AddressMode::ClampToEdge;
  AddressMode addressV = AddressMode::ClampToEdge;
  BorderColor border = BorderColor::OpaqueWhite;
  bool compareEnable = false;  // depth comparison (hardware PCF with a shadow sampler)
  CompareOp compare = CompareOp::LessEqual;
  float maxAnisotropy = 1.0f;
  std::string debugName;
};

// ---- shaders --------------------------------------------------------------------------------------------

enum class ShaderStage : uint8_t { Vertex, Fragment, Compute };
const char* shaderStageName(ShaderStage stage);

// A shader carries the GLSL 450 text (used by OpenGL) and its SPIR-V (used by Vulkan); a backend reads the
// form it needs and reports the other's absence as an error. `name` appears in compile errors.
// `sourceFiles` names the source-string numbers of the text's `#line N M` directives, so a compile error at
// "2:17" is reported as "common/lighting.glsl:17".
struct ShaderDesc {
  ShaderStage stage = ShaderStage::Vertex;
  std::string name;
  std::string glsl;
  std::vector<uint32_t> spirv;
  std::vector<std::string> sourceFiles;
};

// ---- pipelines ------------------------------------------------------------------------------------------

enum class BindingType : uint8_t { UniformBuffer, StorageBuffer, SampledTexture, StorageTexture };
const char* bindingTypeName(BindingType type);

enum class StageFlags : uint8_t {
  None = 0,
  Vertex = 1 << 0,
  Fragment = 1 << 1,
  Compute = 1 << 2,
  Graphics = Vertex | Fragment,
  All = Vertex | Fragment | Compute,
  FlagsTag = 0,
};

// One resource binding a pipeline's shaders declare, as `layout(binding = N)`. Binding numbers are unique
// across types within a pipeline, so the same numbers map onto one Vulkan descriptor set.
struct BindingSlot {
  uint32_t binding = 0;
  BindingType type = BindingType::SampledTexture;
  StageFlags stages = StageFlags::All;
};

struct VertexBufferLayout {
  uint32_t stride = 0;
  bool perInstance = false;
};

struct VertexAttribute {
  uint32_t location = 0;
  uint32_t bufferSlot = 0;
  VertexFormat format = VertexFormat::Float3;
  uint32_t offset = 0;
};

enum class Topology : uint8_t { Triangles, Lines, Points };
enum class CullMode : uint8_t { None, Back, Front };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };
enum class BlendMode : uint8_t { Opaque, Additive, AlphaBlend };

struct RasterState {
  CullMode cull = CullMode::None;
  FrontFace frontFace = FrontFace::CounterClockwise;
  float depthBiasConstant = 0.0f;  // in units of the depth format's resolution
  float depthBiasSlope = 0.0f;     // scaled by the polygon's depth slope
  bool conservative = false;       // reserved: not every backend offers it; ignored when absent
};

struct DepthState {
  bool test = false;
  bool write = false;
  CompareOp compare = CompareOp::Less;
};

struct GraphicsPipelineDesc {
  ShaderHandle vertexShader;
  ShaderHandle fragmentShader;
  std::vector<VertexBufferLayout> vertexBuffers;
  std::vector<VertexAttribute> vertexAttributes;
  Topology topology = Topology::Triangles;
  RasterState raster;
  DepthState depth;
  BlendMode blend = BlendMode::Opaque;
  std::vector<Format> colorFormats;
  Format depthFormat = Format::Undefined;
  std::vector<BindingSlot> bindings;
  std::string debugName;
};

struct ComputePipelineDesc {
  ShaderHandle computeShader;
  std::vector<BindingSlot> bindings;
  std::string debugName;
};

// ---- render passes --------------------------------------------------------------------------------------

enum class LoadOp : uint8_t { Load, Clear, DontCare };
enum class StoreOp : uint8_t { Store, DontCare };

struct ColorAttachment {
  TextureHandle texture;
  uint32_t mipLevel = 0;
  LoadOp load = LoadOp::Clear;
  StoreOp store = StoreOp::Store;
  float clearColor[4] = {0, 0, 0, 0};
};

struct DepthAttachment {
  TextureHandle texture;
  LoadOp load = LoadOp::Clear;
  StoreOp store = StoreOp::Store;
  float clearDepth = 1.0f;
};

struct RenderPassDesc {
  std::vector<ColorAttachment> colors;
  DepthAttachment depth;  // texture null: no depth attachment
  std::string debugName;
};

// ---- state tracking -------------------------------------------------------------------------------------

// The state a resource must be in for its next use. Commands that use a resource in a state other than the
// one it was last transitioned to are errors: backends with explicit barriers (Vulkan) need them, and the
// mock backend checks them.
enum class ResourceState : uint8_t {
  Undefined,
  ShaderRead,    // sampled texture, or storage buffer read
  ShaderWrite,   // storage image or storage buffer written (read-write included)
  RenderTarget,  // colour attachment
  DepthWrite,    // depth attachment
  CopySrc,
  CopyDst,
  VertexBuffer,
  IndexBuffer,
  UniformBuffer,
};
const char* resourceStateName(ResourceState state);

struct Viewport {
  float x = 0, y = 0, width = 0, height = 0;
  float minDepth = 0, maxDepth = 1;
};

struct Rect {
  int32_t x = 0, y = 0;
  uint32_t width = 0, height = 0;
};

}  // namespace dermis::rhi
