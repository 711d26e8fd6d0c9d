#version 450
// One triangle covering the whole viewport, made from the vertex index alone: draw(3) with no vertex buffer.
// Fragment passes that address texels through gl_FragCoord need nothing else, in either framebuffer origin.
void main() {
#ifdef VULKAN
  int index = gl_VertexIndex;
#else
  int index = gl_VertexID;
#endif
  vec2 corner = vec2(float((index << 1) & 2), float(index & 2));  // (0, 0), (2, 0), (0, 2)
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
