#version 450
// A storage image written texel by texel: (x / 255, y / 255, level / 255, 1) into one mip level.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std140, binding = 0) uniform Params { ivec4 size; } params;  // xy: level extent, z: level
layout(rgba8, binding = 1) writeonly uniform image2D target;
void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, params.size.xy))) return;
  imageStore(target, texel, vec4(vec2(texel) / 255.0, float(params.size.z) / 255.0, 1.0));
}
