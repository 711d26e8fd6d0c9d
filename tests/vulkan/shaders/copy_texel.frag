#version 450
// Writes the texel of binding 1 under each fragment (nearest, level 0): a sampled-texture round trip.
layout(binding = 1) uniform sampler2D source;
layout(location = 0) out vec4 outColor;
void main() { outColor = texelFetch(source, ivec2(gl_FragCoord.xy), 0); }
