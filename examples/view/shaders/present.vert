#version 450
// dermis-view's presenter: one triangle covering the viewport, uv spanning [0, 1] over the visible part.
// Shared by the GL presenter (GLSL text) and the Vulkan one (SPIR-V, where VULKAN is defined).
layout(location = 0) out vec2 uv;
void main() {
#ifdef VULKAN
  const int vertex = gl_VertexIndex;
#else
  const int vertex = gl_VertexID;
#endif
  vec2 corner = vec2(float((vertex << 1) & 2), float(vertex & 2));
  uv = corner;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
