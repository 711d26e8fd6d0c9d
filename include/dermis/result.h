// Results and stable message ids of the plugin. The RHI's Result/Error types are shared; the plugin's own
// messages are numbered from 3000 (the RHI's 1000-2999 are in dermis/rhi/message_id.h).
#pragma once

#include <cstdint>
#include <string>

#include "dermis/rhi/result.h"

namespace dermis {

using rhi::Error;
using rhi::ErrorCode;
using rhi::okStatus;
using rhi::Result;
using rhi::Status;

// X(name, number, dotted.identifier)
#define DERMIS_MESSAGE_IDS(X)                                     \
  /* meshes: 3000-3099 */                                         \
  X(MeshEmpty, 3000, "mesh.empty")                                \
  X(MeshIndexOutOfRange, 3001, "mesh.index_out_of_range")         \
  X(MeshAttributeCount, 3002, "mesh.attribute_count")             \
  X(MeshNonFinite, 3003, "mesh.non_finite")                       \
  X(MeshBadFace, 3004, "mesh.bad_face")                           \
  X(MeshBadWeights, 3005, "mesh.bad_weights")                     \
  X(MeshWeightsRenormalised, 3006, "mesh.weights_renormalised")   \
  X(MeshTooLarge, 3007, "mesh.too_large")                         \
  /* glTF import: 3100-3199 */                                    \
  X(GltfParse, 3100, "gltf.parse")                                \
  X(GltfNoMesh, 3101, "gltf.no_mesh")                             \
  X(GltfAccessor, 3102, "gltf.accessor")                          \
  X(GltfSkin, 3103, "gltf.skin")                                  \
  X(GltfHierarchy, 3104, "gltf.hierarchy")                        \
  X(GltfAnimation, 3105, "gltf.animation")                        \
  X(GltfUnsupported, 3106, "gltf.unsupported")                    \
  X(GltfWarning, 3107, "gltf.warning")                            \
  /* textures and images: 3200-3299 */                            \
  X(ImageRead, 3200, "image.read")                                \
  X(ImageFormat, 3201, "image.format")                            \
  X(ImageSize, 3202, "image.size")                                \
  X(ImageWrite, 3203, "image.write")                              \
  X(MaterialDescription, 3204, "material.description")            \
  X(MaterialInvalid, 3205, "material.invalid")                    \
  /* subdivision: 3300-3399 */                                    \
  X(SubdivTopology, 3300, "subdiv.topology")                      \
  X(SubdivLevel, 3301, "subdiv.level")                            \
  /* renderer and passes: 3400-3499 */                            \
  X(RendererSettings, 3400, "renderer.settings")                  \
  X(RendererShader, 3401, "renderer.shader")                      \
  X(RendererResource, 3402, "renderer.resource")                  \
  X(RendererTarget, 3403, "renderer.target")                      \
  X(RendererLights, 3404, "renderer.lights")                      \
  X(RendererShadow, 3405, "renderer.shadow")                      \
  X(RendererNoCharacter, 3406, "renderer.no_character")           \
  X(RendererNoPose, 3407, "renderer.no_pose")                     \
  X(RendererCharacter, 3408, "renderer.character")                \
  /* integrations: 3500-3599 */                                   \
  X(EglNoDisplay, 3500, "egl.no_display")                         \
  X(EglInitialize, 3501, "egl.initialize")                        \
  X(EglNoConfig, 3502, "egl.no_config")                           \
  X(EglContext, 3503, "egl.context")                              \
  X(EglMakeCurrent, 3504, "egl.make_current")                     \
  X(GlfwInit, 3510, "glfw.init")                                  \
  X(GlfwWindow, 3511, "glfw.window")                              \
  /* integrations/gl: 3520-3549 */                                \
  X(GlHostLoader, 3520, "gl_host.loader")                         \
  X(GlHostTarget, 3521, "gl_host.target")                         \
  /* light transport (profiles, reference, kernels): 3600-3649 */ \
  X(ProfileInvalid, 3600, "profile.invalid")                      \
  X(ReferenceSettings, 3601, "reference.settings")                \
  X(ReferenceCache, 3602, "reference.cache")                      \
  X(ReferenceMismatch, 3603, "reference.mismatch")                \
  /* blur kernels and stretch map: 3625-3649 */                   \
  X(KernelSettings, 3625, "kernel.settings")                      \
  X(KernelMillimetresPerUnit, 3626, "kernel.mm_per_unit")         \
  X(KernelProfileFit, 3627, "kernel.profile_fit")

enum class MessageId : uint32_t {
#define DERMIS_MESSAGE_ENUM(name, number, text) name = number,
  DERMIS_MESSAGE_IDS(DERMIS_MESSAGE_ENUM)
#undef DERMIS_MESSAGE_ENUM
};

const char* messageIdName(MessageId id);

Error makeError(ErrorCode code, MessageId id, std::string message);

}  // namespace dermis
