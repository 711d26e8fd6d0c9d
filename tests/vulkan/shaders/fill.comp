#version 450
// out[i] = in[i] * scale + i: storage buffers in and out, a uniform block.
layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform Params { uint count; float scale; } params;
layout(std430, binding = 1) readonly buffer Input { float inputs[]; };
layout(std430, binding = 2) buffer Output { float outputs[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  outputs[i] = inputs[i] * params.scale + float(i);
}
