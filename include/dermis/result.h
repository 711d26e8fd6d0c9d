// Results and stable message ids of the plugin. Result, Error and Status are foundation's
// (dermis/foundation/result.h); the plugin's own ids are below (who owns which numbers:
// dermis/foundation/message_id.h).
#pragma once

#include <cstdint>

#include "dermis/foundation/result.h"

namespace dermis {

// X(name, number, dotted.identifier)
#define DERMIS_MESSAGE_IDS(X)                                                      \
  /* meshes: 3000-3099 */                                                          \
  X(MeshEmpty, 3000, "mesh.empty")                                                 \
  X(MeshIndexOutOfRange, 3001, "mesh.index_out_of_range")                          \
  X(MeshAttributeCount, 3002, "mesh.attribute_count")                              \
  X(MeshNonFinite, 3003, "mesh.non_finite")                                        \
  X(MeshBadFace, 3004, "mesh.bad_face")                                            \
  X(MeshBadWeights, 3005, "mesh.bad_weights")                                      \
  X(MeshWeightsRenormalised, 3006, "mesh.weights_renormalised")                    \
  X(MeshTooLarge, 3007, "mesh.too_large")                                          \
  /* skeletons and animation (validated by the core, named for glTF): 3103-3105 */ \
  X(GltfSkin, 3103, "gltf.skin")                                                   \
  X(GltfHierarchy, 3104, "gltf.hierarchy")                                         \
  X(GltfAnimation, 3105, "gltf.animation")                                         \
  /* materials: 3205 */                                                            \
  X(MaterialInvalid, 3205, "material.invalid")                                     \
  /* subdivision: 3300-3399 */                                                     \
  X(SubdivTopology, 3300, "subdiv.topology")                                       \
  X(SubdivLevel, 3301, "subdiv.level")                                             \
  /* renderer and passes: 3400-3499 */                                             \
  X(RendererSettings, 3400, "renderer.settings")                                   \
  X(RendererShader, 3401, "renderer.shader")                                       \
  X(RendererResource, 3402, "renderer.resource")                                   \
  X(RendererTarget, 3403, "renderer.target")                                       \
  X(RendererLights, 3404, "renderer.lights")                                       \
  X(RendererShadow, 3405, "renderer.shadow")                                       \
  X(RendererNoCharacter, 3406, "renderer.no_character")                            \
  X(RendererNoPose, 3407, "renderer.no_pose")                                      \
  X(RendererCharacter, 3408, "renderer.character")                                 \
  /* diffusion profiles: 3600 */                                                   \
  X(ProfileInvalid, 3600, "profile.invalid")                                       \
  /* blur kernels and stretch map: 3625-3649 */                                    \
  X(KernelSettings, 3625, "kernel.settings")                                       \
  X(KernelMillimetresPerUnit, 3626, "kernel.mm_per_unit")                          \
  X(KernelProfileFit, 3627, "kernel.profile_fit")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_MESSAGE_IDS);

}  // namespace dermis
