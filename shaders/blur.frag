#version 450
// The Poisson-disc blur as a full-screen pass (with fullscreen.vert) into an RGBA16F render target: one fragment
// per texel. Gives the values of blur.comp (the same kernel function).
#include "include/dermis/blur.glsl"

layout(std140, binding = 0) uniform BlurParams { DermisBlurParams blur; };
layout(binding = 1) uniform sampler2D dilatedLight;
layout(binding = 3) uniform sampler2D stretchMap;  // StretchPass: mm per texel along u, v

layout(location = 0) out vec4 outLight;

void main() {
  // Fragment centres sit at texel centres, and framebuffer row 0 is texel row 0 in GL and Vulkan alike.
  outLight = dermisPoissonBlur(dilatedLight, stretchMap, ivec2(gl_FragCoord.xy), blur);
}
