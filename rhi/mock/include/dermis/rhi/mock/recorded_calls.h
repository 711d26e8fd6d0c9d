// The mock device's recorded stream: one plain struct per Device or CommandList call, with its full
// arguments, so tests can assert on exactly what a frame did.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/handles.h"
#include "dermis/rhi/message_id.h"

namespace dermis::rhi::mock {

// Command lists are numbered from 1 in creation order; 0 means "no list" (a foreign list passed to submit).
using ListId = uint32_t;

// A handle as recorded, with the name its object had at that moment (debugName, or ShaderDesc::name), so a
// stream reads the same after the object is destroyed. Unnamed objects print as "texture#3" (slot index).
template <class H>
struct Ref {
  H handle;
  std::string name;
  friend bool operator==(const Ref&, const Ref&) = default;
};

// ---- device calls: `error` is the MessageId of the error the call returned, None when it succeeded ------

struct CreateBufferCall {
  BufferDesc desc;
  uint64_t initialDataSize = 0;
  Ref<BufferHandle> buffer;
  MessageId error = MessageId::None;
};
struct CreateTextureCall {
  TextureDesc desc;
  Ref<TextureHandle> texture;
  MessageId error = MessageId::None;
};
struct CreateSamplerCall {
  SamplerDesc desc;
  Ref<SamplerHandle> sampler;
  MessageId error = MessageId::None;
};
struct CreateShaderCall {
  ShaderDesc desc;
  Ref<ShaderHandle> shader;
  MessageId error = MessageId::None;
};
struct CreateGraphicsPipelineCall {
  GraphicsPipelineDesc desc;
  Ref<ShaderHandle> vertexShader;  // desc's shaders, named
  Ref<ShaderHandle> fragmentShader;
  Ref<PipelineHandle> pipeline;
  MessageId error = MessageId::None;
};
struct CreateComputePipelineCall {
  ComputePipelineDesc desc;
  Ref<ShaderHandle> computeShader;
  Ref<PipelineHandle> pipeline;
  MessageId error = MessageId::None;
};
struct CreateTimestampPoolCall {
  uint32_t count = 0;
  Ref<QueryPoolHandle> pool;
  MessageId error = MessageId::None;
};

struct DestroyBufferCall {
  Ref<BufferHandle> buffer;
  MessageId error = MessageId::None;
};
struct DestroyTextureCall {
  Ref<TextureHandle> texture;
  MessageId error = MessageId::None;
};
struct DestroySamplerCall {
  Ref<SamplerHandle> sampler;
  MessageId error = MessageId::None;
};
struct DestroyShaderCall {
  Ref<ShaderHandle> shader;
  MessageId error = MessageId::None;
};
struct DestroyPipelineCall {
  Ref<PipelineHandle> pipeline;
  MessageId error = MessageId::None;
};
struct DestroyTimestampPoolCall {
  Ref<QueryPoolHandle> pool;
  MessageId error = MessageId::None;
};

struct WriteBufferCall {
  Ref<BufferHandle> buffer;
  uint64_t offset = 0;
  uint64_t size = 0;
  MessageId error = MessageId::None;
};
struct WriteTextureCall {
  Ref<TextureHandle> texture;
  uint32_t mipLevel = 0;
  uint64_t size = 0;
  MessageId error = MessageId::None;
};
struct CreateCommandListCall {
  ListId list = 0;
  MessageId error = MessageId::None;
};
struct SubmitCall {
  ListId list = 0;
  MessageId error = MessageId::None;
};
struct WaitIdleCall {
  MessageId error = MessageId::None;
};
struct ReadBufferCall {
  Ref<BufferHandle> buffer;
  uint64_t offset = 0;
  uint64_t size = 0;
  MessageId error = MessageId::None;
};
struct ReadTimestampsCall {
  Ref<QueryPoolHandle> pool;
  uint32_t first = 0;
  uint32_t count = 0;
  MessageId error = MessageId::None;
};

// ---- command-list calls: `list` is the id of the list that recorded it ----------------------------------

struct BeginRenderPassCall {
  ListId list = 0;
  RenderPassDesc desc;
  std::vector<Ref<TextureHandle>> colorTextures;  // desc.colors[i].texture, named
  Ref<TextureHandle> depthTexture;
};
struct EndRenderPassCall {
  ListId list = 0;
};
struct SetViewportCall {
  ListId list = 0;
  Viewport viewport;
};
struct SetScissorCall {
  ListId list = 0;
  Rect rect;
};
struct BindPipelineCall {
  ListId list = 0;
  Ref<PipelineHandle> pipeline;
};
struct BindVertexBufferCall {
  ListId list = 0;
  uint32_t slot = 0;
  Ref<BufferHandle> buffer;
  uint64_t offset = 0;
};
struct BindIndexBufferCall {
  ListId list = 0;
  Ref<BufferHandle> buffer;
  IndexType type = IndexType::UInt32;
  uint64_t offset = 0;
};
struct BindUniformBufferCall {
  ListId list = 0;
  uint32_t binding = 0;
  Ref<BufferHandle> buffer;
  uint64_t offset = 0;
  uint64_t size = 0;  // 0: to the end of the buffer
};
struct BindStorageBufferCall {
  ListId list = 0;
  uint32_t binding = 0;
  Ref<BufferHandle> buffer;
  uint64_t offset = 0;
  uint64_t size = 0;  // 0: to the end of the buffer
};
struct BindTextureCall {
  ListId list = 0;
  uint32_t binding = 0;
  Ref<TextureHandle> texture;
  Ref<SamplerHandle> sampler;
};
struct BindStorageTextureCall {
  ListId list = 0;
  uint32_t binding = 0;
  Ref<TextureHandle> texture;
  uint32_t mipLevel = 0;
};
struct PushUniformsCall {
  ListId list = 0;
  uint32_t binding = 0;
  std::vector<std::byte> data;
};
struct DrawCall {
  ListId list = 0;
  uint32_t vertexCount = 0;
  uint32_t instanceCount = 1;
  uint32_t firstVertex = 0;
  uint32_t firstInstance = 0;
};
struct DrawIndexedCall {
  ListId list = 0;
  uint32_t indexCount = 0;
  uint32_t instanceCount = 1;
  uint32_t firstIndex = 0;
  int32_t vertexOffset = 0;
  uint32_t firstInstance = 0;
};
struct DispatchCall {
  ListId list = 0;
  uint32_t groupsX = 1;
  uint32_t groupsY = 1;
  uint32_t groupsZ = 1;
};
struct CopyBufferCall {
  ListId list = 0;
  Ref<BufferHandle> src;
  uint64_t srcOffset = 0;
  Ref<BufferHandle> dst;
  uint64_t dstOffset = 0;
  uint64_t size = 0;
};
struct UpdateBufferCall {
  ListId list = 0;
  Ref<BufferHandle> dst;
  uint64_t offset = 0;
  std::vector<std::byte> data;
};
struct CopyTextureToBufferCall {
  ListId list = 0;
  Ref<TextureHandle> src;
  uint32_t mipLevel = 0;
  Ref<BufferHandle> dst;
  uint64_t dstOffset = 0;
};
struct CopyTextureCall {
  ListId list = 0;
  Ref<TextureHandle> src;
  Ref<TextureHandle> dst;
};
struct TransitionTextureCall {
  ListId list = 0;
  Ref<TextureHandle> texture;
  ResourceState state = ResourceState::Undefined;
};
struct TransitionBufferCall {
  ListId list = 0;
  Ref<BufferHandle> buffer;
  ResourceState state = ResourceState::Undefined;
};
struct WriteTimestampCall {
  ListId list = 0;
  Ref<QueryPoolHandle> pool;
  uint32_t index = 0;
};
struct BeginDebugLabelCall {
  ListId list = 0;
  std::string label;
};
struct EndDebugLabelCall {
  ListId list = 0;
};

using RecordedCall = std::variant<
    CreateBufferCall, CreateTextureCall, CreateSamplerCall, CreateShaderCall, CreateGraphicsPipelineCall,
    CreateComputePipelineCall, CreateTimestampPoolCall, DestroyBufferCall, DestroyTextureCall,
    DestroySamplerCall, DestroyShaderCall, DestroyPipelineCall, DestroyTimestampPoolCall, WriteBufferCall,
    WriteTextureCall, CreateCommandListCall, SubmitCall, WaitIdleCall, ReadBufferCall, ReadTimestampsCall,
    BeginRenderPassCall, EndRenderPassCall, SetViewportCall, SetScissorCall, BindPipelineCall,
    BindVertexBufferCall, BindIndexBufferCall, BindUniformBufferCall, BindStorageBufferCall, BindTextureCall,
    BindStorageTextureCall, PushUniformsCall, DrawCall, DrawIndexedCall, DispatchCall, CopyBufferCall, UpdateBufferCall,
    CopyTextureToBufferCall, CopyTextureCall, TransitionTextureCall, TransitionBufferCall, WriteTimestampCall,
    BeginDebugLabelCall, EndDebugLabelCall>;

// True for calls recorded into a command list (they carry `list`).
bool isCommandCall(const RecordedCall& call);

// One stable line per call, e.g.
//   createTexture "light" 512x512 RGBA16F usage=Sampled|RenderTarget
//   list#1 transition "light" RenderTarget
//   createTexture "empty" 0x0 RGBA8 usage=Sampled -> error rhi.texture.zero_size
// Objects print by name ("light"), unnamed ones by slot (texture#3), null handles as "null".
std::string toString(const RecordedCall& call);

// "Sampled|RenderTarget"; "None" for no flags.
std::string textureUsageString(TextureUsage usage);
std::string bufferUsageString(BufferUsage usage);

}  // namespace dermis::rhi::mock
