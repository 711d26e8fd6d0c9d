#version 450
// Two counter-clockwise triangles covering a rectangle, without any vertex buffer (draw(6)).
layout(std140, binding = 0) uniform Rect { vec4 bounds; vec4 color; float depth; } rect;
void main() {
  const int corner[6] = int[](0, 1, 2, 2, 1, 3);
  int c = corner[gl_VertexIndex];
  vec2 p = vec2((c & 1) != 0 ? rect.bounds.z : rect.bounds.x, (c & 2) != 0 ? rect.bounds.w : rect.bounds.y);
  gl_Position = vec4(p, rect.depth, 1.0);
}
