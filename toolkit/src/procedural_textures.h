// Building blocks of the default head's procedural material (makeDefaultHeadMaterial in default_scene.h):
// noise that tiles around the head's UV seam, and tangent-space normals from a height field.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/material.h"

namespace dermis::procedural {

// Smooth value noise in [0, 1] on a unit lattice, periodic in x with `periodX` cells so a map wrapping around
// the head has no seam. Deterministic: the same arguments give the same value on every platform.
float valueNoise(glm::vec2 p, int periodX, uint32_t seed);

// `octaves` of valueNoise, each twice the frequency (and period) and half the amplitude of the last,
// normalised back to [0, 1].
float fractalNoise(glm::vec2 p, int periodX, int octaves, uint32_t seed);

// Tangent-space unit normals of a height field whose values are in texel widths, by central differences: x
// along +u (columns), y along +v (rows), so the map's green convention is NormalGreen::PlusV. Columns wrap
// (the default head's maps are periodic across u), rows clamp.
std::vector<glm::vec3> normalsFromHeights(const TextureData<float>& heights);

}  // namespace dermis::procedural
