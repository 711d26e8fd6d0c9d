#version 450
// The stretch map (d'Eon & Luebke, GPU Gems 3 ch. 14): millimetres of skin per texel along u (x) and v (y).
// One fragment is one texel, so the screen-space derivatives of the world position are its derivatives per
// texel. World position is affine in uv within a triangle, so they are exact (helper invocations at a
// triangle's edge extrapolate the same plane). Alpha 1 marks coverage, as in the light texture.
layout(std140, binding = 0) uniform StretchParams {
  mat4 model;
  vec4 scale;
}
params;

layout(location = 0) in vec3 worldPosition;
layout(location = 0) out vec4 outStretch;

void main() {
  // Clamped to the largest finite half, so even a triangle with a degenerate uv span stays finite.
  vec2 stretch = vec2(length(dFdxFine(worldPosition)), length(dFdyFine(worldPosition))) * params.scale.x;
  outStretch = vec4(min(stretch, vec2(65504.0)), 0.0, 1.0);
}
