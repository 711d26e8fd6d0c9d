#version 450
layout(std140, binding = 0) uniform Rect { vec4 bounds; vec4 color; float depth; } rect;
layout(location = 0) out vec4 outColor;
void main() { outColor = rect.color; }
