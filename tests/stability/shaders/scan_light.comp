#version 450
// Scans a light texture on the device, one invocation per row: counts its non-finite texels, its covered
// (alpha > 0) texels, and the covered ones off the expected irradiance by more than the relative tolerance.
layout(local_size_x = 64) in;
layout(binding = 0) uniform sampler2D light;
layout(std140, binding = 1) uniform ScanParams {
  vec4 expected;  // rgb: the exact irradiance; w: relative tolerance
  ivec4 size;
} params;
layout(std430, binding = 2) writeonly buffer Rows { uvec4 rows[]; };  // non-finite, covered, covered but off
void main() {
  int y = int(gl_GlobalInvocationID.x);
  if (y >= params.size.y) return;
  uint nonFinite = 0u, covered = 0u, off = 0u;
  for (int x = 0; x < params.size.x; ++x) {
    vec4 t = texelFetch(light, ivec2(x, y), 0);
    if (any(isnan(t)) || any(isinf(t))) {
      ++nonFinite;
    } else if (t.a > 0.0) {
      ++covered;
      if (any(greaterThan(abs(t.rgb - params.expected.rgb), params.expected.rgb * params.expected.w))) ++off;
    }
  }
  rows[y] = uvec4(nonFinite, covered, off, 0u);
}
