#version 450
// dermis-view's presenter: shows a device texture in the window, sRGB-encoded for display.
// Sampling decodes sRGB textures to linear, so every format arrives linear and is encoded the same way; the
// window's framebuffer is not sRGB-capable everywhere (Xvfb's GL visuals are not) and the Vulkan swapchain is
// UNORM, so the shader encodes itself (Dear ImGui's colours, drawn after, are meant for such a target too).
#ifdef VULKAN
layout(set = 0, binding = 0) uniform sampler2D source;
layout(push_constant) uniform Display {
  int grey;     // single-channel formats (depth, blur size) show as grey
  float scale;  // multiplies the linear value before encoding
} display;
#define DISPLAY_GREY (display.grey != 0)
#define DISPLAY_SCALE display.scale
#else
layout(binding = 0) uniform sampler2D source;
uniform bool grey;
uniform float scale;
#define DISPLAY_GREY grey
#define DISPLAY_SCALE scale
#endif
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
vec3 encodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  vec4 texel = texture(source, uv);
  vec3 value = DISPLAY_GREY ? texel.rrr : texel.rgb;
  colour = vec4(encodeSrgb(value * DISPLAY_SCALE), 1.0);
}
