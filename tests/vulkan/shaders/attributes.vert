#version 450
// Vertex buffers: position (slot 0, per vertex) and colour (slot 1, per instance), with an index buffer.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 vertexColor;
void main() {
  vertexColor = color;
  gl_Position = vec4(position + vec2(float(gl_InstanceIndex), 0.0), 0.0, 1.0);
}
