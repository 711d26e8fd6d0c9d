// One 1D pass of the separable Gaussian kernels (d'Eon & Luebke, GPU Gems 3 ch. 14), shared by the variants of
// gaussian_blur.comp. DermisGaussianParams must match dermis::gpu::GaussianBlurUniforms (src/gpu/gpu_types.h)
// under std140; the CPU reference in tools/reference/oracles/gaussian_blur_reference.cpp mirrors every step here.
//
// Shared-memory tile: a work group covers DERMIS_GAUSSIAN_ROWS rows (or columns, for the pass along v) of
// DERMIS_GAUSSIAN_ROW texels and first loads each row's span plus DERMIS_GAUSSIAN_MARGIN texels either side
// into dermisGaussianTile, once; every tap inside the span reads the tile. A tap past the margin (a reach
// wider than the margin: large sigmas, small texels) reads the texture instead, so the result never depends
// on the tile's size.
#ifndef DERMIS_GAUSSIAN_BLUR_GLSL
#define DERMIS_GAUSSIAN_BLUR_GLSL

struct DermisGaussianParams {
  vec4 sigmaMm;   // xyz: sigma of this pass per channel, mm at blur size 1
  vec4 weight;    // xyz: weight of this step's result in the output (vertical passes)
  vec4 identity;  // xyz: weight of the unblurred light (the first vertical pass starts the sum with it)
  ivec4 size;     // xy: texture size; z: taps (odd); w: direction, 0 along u (x), 1 along v (y)
  ivec4 mode;     // x: accumulation, 0 none, 1 first (sum = identity x light + weight x result),
                  //    2 add (sum += weight x result)
};

#define DERMIS_SUB_TEXEL_SIGMA 0.25
#define DERMIS_GAUSSIAN_EXTENT 3.0
// 3 taps: the 3-point Gauss-Hermite rule (nodes 0, +-sqrt(3) sigma; weights 2/3, 1/6, 1/6), whose variance
// is sigma^2. Evenly over +-3 sigma they would sit at 0 and +-3 sigma with weights 1 and 0.011: variance
// 0.19 sigma^2, nearly no blur. From 5 taps the even spacing's variance is 0.99-1.0 sigma^2.
#define DERMIS_GAUSS_HERMITE_3_NODE 1.7320508
#define DERMIS_GAUSS_HERMITE_3_CENTRE_WEIGHT 4.0
#define DERMIS_MIN_MM_PER_TEXEL 1e-3

// The tile: GaussianBlurPass's dispatch sizes follow ROW and ROWS (kTileAlong, kTileAcross there). 128
// invocations, the most Vulkan guarantees.
#define DERMIS_GAUSSIAN_ROW 64
#define DERMIS_GAUSSIAN_ROWS 2
#define DERMIS_GAUSSIAN_MARGIN 64
#define DERMIS_GAUSSIAN_SPAN (DERMIS_GAUSSIAN_ROW + 2 * DERMIS_GAUSSIAN_MARGIN)

shared vec4 dermisGaussianTile[DERMIS_GAUSSIAN_ROWS][DERMIS_GAUSSIAN_SPAN];

// Where this invocation works: its texel, its row of the tile, and the texel index along the pass where the
// row's span starts.
struct DermisGaussianPlace {
  ivec2 texel;
  int row;
  int along;      // the texel's index along the pass direction
  int spanStart;  // along-index of dermisGaussianTile[row][0]
};

ivec2 dermisGaussianAxis(DermisGaussianParams params) {
  return params.size.w == 0 ? ivec2(1, 0) : ivec2(0, 1);
}

// Along u, consecutive invocations go along the row; along v they go across the columns first, so a
// subgroup's loads and stores touch neighbouring texels of a row in both passes.
DermisGaussianPlace dermisGaussianPlace(DermisGaussianParams params) {
  uint index = gl_LocalInvocationIndex;
  bool alongU = params.size.w == 0;
  int position = int(alongU ? index % DERMIS_GAUSSIAN_ROW : index / DERMIS_GAUSSIAN_ROWS);
  int row = int(alongU ? index / DERMIS_GAUSSIAN_ROW : index % DERMIS_GAUSSIAN_ROWS);
  int spanStart = int(gl_WorkGroupID.x) * DERMIS_GAUSSIAN_ROW - DERMIS_GAUSSIAN_MARGIN;
  int along = spanStart + DERMIS_GAUSSIAN_MARGIN + position;
  int across = int(gl_WorkGroupID.y) * DERMIS_GAUSSIAN_ROWS + row;
  ivec2 texel = alongU ? ivec2(along, across) : ivec2(across, along);
  return DermisGaussianPlace(texel, row, along, spanStart);
}

// Every invocation of the work group, in range or not, loads its share of the tile (clamp-to-edge, like the
// taps); ends with the barrier.
void dermisGaussianLoadTile(sampler2D source, DermisGaussianParams params, DermisGaussianPlace place) {
  bool alongU = params.size.w == 0;
  int extent = alongU ? params.size.x : params.size.y;
  int across = clamp(alongU ? place.texel.y : place.texel.x, 0, (alongU ? params.size.y : params.size.x) - 1);
  int position = place.along - place.spanStart - DERMIS_GAUSSIAN_MARGIN;
  for (int j = position; j < DERMIS_GAUSSIAN_SPAN; j += DERMIS_GAUSSIAN_ROW) {
    int along = clamp(place.spanStart + j, 0, extent - 1);
    dermisGaussianTile[place.row][j] = texelFetch(source, alongU ? ivec2(along, across) : ivec2(across, along), 0);
  }
  barrier();
}

// The texel at along-index `i` (already clamped to the texture) of this invocation's row.
vec4 dermisGaussianFetch(sampler2D source, DermisGaussianPlace place, int i, DermisGaussianParams params) {
  int local = i - place.spanStart;
  if (local >= 0 && local < DERMIS_GAUSSIAN_SPAN) return dermisGaussianTile[place.row][local];
  return texelFetch(source, place.texel + dermisGaussianAxis(params) * (i - place.along), 0);
}

// The channels in `channels` (1 where the channel is blurred by this sigma) of the 1D Gaussian at the texel,
// `sigmaTexels` wide along the pass: taps evenly over +-3 sigma with weights exp(-x^2 / 2) (3 taps:
// Gauss-Hermite, above), each tap linear between its two texels (clamp-to-edge). A tap whose texel of
// non-zero weight is uncovered (alpha not > 0) is dropped and the rest renormalised, as in the Poisson blur,
// so no light comes in from outside the charts. Channels of equal sigma share the taps: the drop rule and
// weights depend on the sigma only.
vec3 dermisGaussianTaps(sampler2D source, DermisGaussianPlace place, float sigmaTexels,
                        DermisGaussianParams params) {
  int extent = params.size.w == 0 ? params.size.x : params.size.y;
  int halfTaps = params.size.z / 2;
  bool hermite = halfTaps == 1;
  float spacing = hermite ? DERMIS_GAUSS_HERMITE_3_NODE : DERMIS_GAUSSIAN_EXTENT / float(max(halfTaps, 1));
  vec3 sum = vec3(0.0);
  float weightSum = 0.0;
  for (int i = -halfTaps; i <= halfTaps; ++i) {
    float x = float(i) * spacing;
    float f = float(place.along) + x * sigmaTexels;  // texel-centre coordinates: centre of `along` is `along`
    float base = floor(f);
    float t = f - base;
    int i0 = clamp(int(base), 0, extent - 1), i1 = clamp(int(base) + 1, 0, extent - 1);
    vec4 a = dermisGaussianFetch(source, place, i0, params);
    vec4 b = dermisGaussianFetch(source, place, i1, params);
    if ((t < 1.0 && !(a.a > 0.0)) || (t > 0.0 && !(b.a > 0.0))) continue;
    float w = hermite ? (i == 0 ? DERMIS_GAUSS_HERMITE_3_CENTRE_WEIGHT : 1.0) : exp(-0.5 * x * x);
    sum += w * (a.rgb + t * (b.rgb - a.rgb));
    weightSum += w;
  }
  // The centre tap (x = 0, t = 0) reads the covered texel itself alone, so weightSum > 0.
  return sum / weightSum;
}

// The pass's result at the invocation's texel (in range; the tile loaded): rgb blurred per channel, alpha
// kept. Uncovered texels (alpha 0), texels without a stretch (outside the dilation band) and channels whose
// sigma is below DERMIS_SUB_TEXEL_SIGMA texels here come back unblurred.
vec4 dermisGaussianBlur(sampler2D source, sampler2D stretch, DermisGaussianPlace place,
                        DermisGaussianParams params) {
  vec4 centre = dermisGaussianTile[place.row][place.along - place.spanStart];
  vec4 s = texelFetch(stretch, place.texel, 0);
  if (!(centre.a > 0.0) || !(s.a > 0.0)) return centre;
  float mmPerTexel = max(params.size.w == 0 ? s.x : s.y, DERMIS_MIN_MM_PER_TEXEL);
  vec3 sigmaTexels = centre.a * params.sigmaMm.xyz / mmPerTexel;
  vec4 result = centre;
  bvec3 done = not(greaterThanEqual(sigmaTexels, vec3(DERMIS_SUB_TEXEL_SIGMA)));  // NaN: unblurred
  for (int c = 0; c < 3; ++c) {
    if (done[c]) continue;
    vec3 blurred = dermisGaussianTaps(source, place, sigmaTexels[c], params);
    for (int k = c; k < 3; ++k)
      if (!done[k] && sigmaTexels[k] == sigmaTexels[c]) {
        result[k] = blurred[k];
        done[k] = true;
      }
  }
  return result;
}

#endif
