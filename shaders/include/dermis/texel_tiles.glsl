// The tile list of a texel -> surface map (passes/texel_surface_map.h), shared by the compute passes that
// dispatch one 8 x 8 group per non-empty tile: the count, then each tile as x | y << 16. Groups are laid out
// in rows (dispatchTiles on the host), so a few groups past the list may run; they get no texel.
#ifndef DERMIS_TEXEL_TILES_GLSL
#define DERMIS_TEXEL_TILES_GLSL

#define DERMIS_TEXEL_TILE 8

// The texel this invocation handles, or (-1, -1) when its group lies past the list.
ivec2 dermisTileTexel(uint tileIndexInList, uint tileCount, uint packedTile) {
  if (tileIndexInList >= tileCount) return ivec2(-1);
  ivec2 tile = ivec2(packedTile & 0xFFFFu, packedTile >> 16);
  return tile * DERMIS_TEXEL_TILE + ivec2(gl_LocalInvocationID.xy);
}

// The index in the list of this invocation's group.
uint dermisTileIndex() {
  return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
}

#endif
