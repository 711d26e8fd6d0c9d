// One 1D pass of the separable Gaussian kernels (d'Eon & Luebke, GPU Gems 3 ch. 14), shared by the variants of
// gaussian_blur.comp. DermisGaussianParams must match dermis::gpu::GaussianBlurUniforms (src/gpu/gpu_types.h)
// under std140; the CPU reference in tests/plugin/gaussian_blur_reference.cpp mirrors every step here.
#ifndef DERMIS_GAUSSIAN_BLUR_GLSL
#define DERMIS_GAUSSIAN_BLUR_GLSL

struct DermisGaussianParams {
  vec4 sigmaMm;   // xyz: sigma of this pass per channel, mm at blur size 1
  vec4 weight;    // xyz: weight of this step's result in the output (vertical passes)
  vec4 identity;  // xyz: weight of the unblurred light (the first horizontal pass initialises the sum with it)
  ivec4 size;     // xy: texture size; z: taps (odd); w: direction, 0 along u (x), 1 along v (y)
  ivec4 mode;     // x: accumulation, 0 none, 1 init (sum = identity x source), 2 add (sum += weight x result)
};

#define DERMIS_SUB_TEXEL_SIGMA 0.25
#define DERMIS_GAUSSIAN_EXTENT 3.0
// 3 taps: the 3-point Gauss-Hermite rule (nodes 0, +-sqrt(3) sigma; weights 2/3, 1/6, 1/6), whose variance
// is sigma^2. Evenly over +-3 sigma they would sit at 0 and +-3 sigma with weights 1 and 0.011: variance
// 0.19 sigma^2, nearly no blur. From 5 taps the even spacing's variance is 0.99-1.0 sigma^2.
#define DERMIS_GAUSS_HERMITE_3_NODE 1.7320508
#define DERMIS_GAUSS_HERMITE_3_CENTRE_WEIGHT 4.0
#define DERMIS_MIN_MM_PER_TEXEL 1e-3

// One channel of the 1D Gaussian at `texel`, `sigmaTexels` wide along `direction`: taps evenly over
// +-3 sigma with weights exp(-x^2 / 2) (3 taps: Gauss-Hermite, above), each tap linear between its two
// texels (clamp-to-edge). A tap whose texel of non-zero weight is uncovered (alpha not > 0) is dropped and
// the rest renormalised, as in the Poisson blur, so no light comes in from outside the charts.
float dermisGaussianChannel(sampler2D source, ivec2 texel, float sigmaTexels, int channel,
                            DermisGaussianParams params) {
  ivec2 axis = params.size.w == 0 ? ivec2(1, 0) : ivec2(0, 1);
  int extent = params.size.w == 0 ? params.size.x : params.size.y;
  int along = params.size.w == 0 ? texel.x : texel.y;
  int halfTaps = params.size.z / 2;
  bool hermite = halfTaps == 1;
  float spacing = hermite ? DERMIS_GAUSS_HERMITE_3_NODE : DERMIS_GAUSSIAN_EXTENT / float(max(halfTaps, 1));
  float sum = 0.0, weightSum = 0.0;
  for (int i = -halfTaps; i <= halfTaps; ++i) {
    float x = float(i) * spacing;
    float f = float(along) + x * sigmaTexels;  // texel-centre coordinates: centre of `along` is `along`
    float base = floor(f);
    float t = f - base;
    int i0 = clamp(int(base), 0, extent - 1), i1 = clamp(int(base) + 1, 0, extent - 1);
    vec4 a = texelFetch(source, texel + axis * (i0 - along), 0);
    vec4 b = texelFetch(source, texel + axis * (i1 - along), 0);
    if ((t < 1.0 && !(a.a > 0.0)) || (t > 0.0 && !(b.a > 0.0))) continue;
    float w = hermite ? (i == 0 ? DERMIS_GAUSS_HERMITE_3_CENTRE_WEIGHT : 1.0) : exp(-0.5 * x * x);
    sum += w * (a[channel] + t * (b[channel] - a[channel]));
    weightSum += w;
  }
  // The centre tap (x = 0, t = 0) reads the covered texel itself alone, so weightSum > 0.
  return sum / weightSum;
}

// The pass's result at `texel`: rgb blurred per channel, alpha kept. Uncovered texels (alpha 0), texels
// without a stretch (outside the dilation band) and channels whose sigma is below DERMIS_SUB_TEXEL_SIGMA
// texels here come back unblurred.
vec4 dermisGaussianBlur(sampler2D source, sampler2D stretch, ivec2 texel, DermisGaussianParams params) {
  vec4 centre = texelFetch(source, texel, 0);
  vec4 s = texelFetch(stretch, texel, 0);
  if (!(centre.a > 0.0) || !(s.a > 0.0)) return centre;
  float mmPerTexel = max(params.size.w == 0 ? s.x : s.y, DERMIS_MIN_MM_PER_TEXEL);
  vec3 sigmaTexels = centre.a * params.sigmaMm.xyz / mmPerTexel;
  vec4 result = centre;
  for (int c = 0; c < 3; ++c)
    if (sigmaTexels[c] >= DERMIS_SUB_TEXEL_SIGMA)
      result[c] = dermisGaussianChannel(source, texel, sigmaTexels[c], c, params);
  return result;
}

#endif
