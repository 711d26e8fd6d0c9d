#version 450
// Dilation, step 2 of 3: one jump-flooding round (Rong and Tan, "Jump Flooding in GPU with Applications to Voronoi
// Diagram and Distance Transform", I3D 2006). Each texel keeps the nearest of the seeds held by itself and by its
// eight neighbours `step` texels away.
#include "include/dermis/shared/constants.h"
layout(local_size_x = DERMIS_TILE_SIZE, local_size_y = DERMIS_TILE_SIZE) in;

layout(std140, binding = 0) uniform DilationParams {
  uvec4 sizeAndStep;  // xy: texture size; z: step in texels
} params;
layout(std430, binding = 1) readonly buffer SeedsIn { uint seedsIn[]; };
layout(std430, binding = 2) writeonly buffer SeedsOut { uint seedsOut[]; };

const uint kNoSeed = 0xFFFFFFFFu;

// Squared distance from `texel` to a seed (packed x | y << 16, see dilate_seed.comp).
int squaredDistance(uint seed, ivec2 texel) {
  ivec2 d = ivec2(int(seed & 0xFFFFu), int(seed >> 16)) - texel;
  return d.x * d.x + d.y * d.y;
}

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(params.sizeAndStep.xy);
  if (any(greaterThanEqual(texel, size))) return;
  int step = int(params.sizeAndStep.z);
  uint best = seedsIn[texel.y * size.x + texel.x];
  int bestDistance = best != kNoSeed ? squaredDistance(best, texel) : 0x7FFFFFFF;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 neighbour = texel + ivec2(dx, dy) * step;
      if ((dx == 0 && dy == 0) || any(lessThan(neighbour, ivec2(0))) || any(greaterThanEqual(neighbour, size)))
        continue;
      uint seed = seedsIn[neighbour.y * size.x + neighbour.x];
      if (seed == kNoSeed) continue;
      int distance = squaredDistance(seed, texel);
      // Strictly nearer: ties keep the texel's own seed, then the first in scan order.
      if (distance < bestDistance) {
        best = seed;
        bestDistance = distance;
      }
    }
  }
  seedsOut[texel.y * size.x + texel.x] = best;
}
