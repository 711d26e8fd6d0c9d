// Deciding a frame's facts (graph/frame_facts.h) from the renderer's arguments and characters, once a frame,
// before any pass declares itself.
#pragma once

#include <cstdint>
#include <span>

#include "dermis/frame.h"
#include "dermis/lights.h"
#include "dermis/rhi/device.h"
#include "graph/frame_facts.h"
#include "model/profile_cache.h"
#include "passes/character.h"

namespace dermis {

// Validates the arguments (lights, settings, target) and decides the frame's facts.
Result<FrameFacts> frameFacts(const Camera& camera, std::span<const Light> lights,
                              const RenderSettings& settings, const FrameTarget& target,
                              const rhi::DeviceInfo& device, ProfileCache& profiles);

Result<CharacterFacts> characterFacts(const FrameFacts& frame, uint32_t id, const Character& c,
                                      ProfileCache& profiles);

}  // namespace dermis
