// The state snapshot: a table of queries, each named after its GL enum, read through the reader's own glad
// table. Indexed state is read for every index the context has (its GL_MAX_* limits).
#include "dermis/integrations/gl_state.h"

#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <string_view>
#include <utility>

namespace dermis::gl {
namespace {

#define DERMIS_NAMED(e) std::pair<GLenum, const char*>(e, #e)

GLADapiproc loadFunction(void* userptr, const char* name) {
  return reinterpret_cast<GLADapiproc>((*static_cast<rhi::gl::GetProcAddressFn*>(userptr))(name));
}

// Appending instead of operator+: GCC 12 reports a false -Wrestrict in inlined string concatenation.
std::string concat(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (std::string_view part : parts) text.append(part);
  return text;
}

std::string formatValues(const std::vector<double>& values) {
  std::string text;
  for (double v : values) {
    char number[32];
    std::snprintf(number, sizeof number, "%.9g", v);
    text.append(text.empty() ? "" : " ").append(number);
  }
  return text.empty() ? "(absent)" : text;
}

// Collects entries; each helper reads one kind of query.
class Collector {
 public:
  explicit Collector(const GladGLContext& gl) : gl_(gl) {}

  GlStateSnapshot take() { return std::move(entries_); }

  GLint limit(GLenum name) const {
    GLint value = 0;
    gl_.GetIntegerv(name, &value);
    return std::max(value, 0);
  }

  void integers(std::pair<GLenum, const char*> e, int count = 1, const std::string& prefix = {}) {
    std::array<GLint64, 4> v{};
    gl_.GetInteger64v(e.first, v.data());
    add(concat({prefix, e.second}), v.data(), count);
  }
  void floats(std::pair<GLenum, const char*> e, int count = 1) {
    std::array<GLfloat, 4> v{};
    gl_.GetFloatv(e.first, v.data());
    add(e.second, v.data(), count);
  }
  void booleans(std::pair<GLenum, const char*> e, int count = 1) {
    std::array<GLboolean, 4> v{};
    gl_.GetBooleanv(e.first, v.data());
    add(e.second, v.data(), count);
  }
  void enabled(std::pair<GLenum, const char*> e) {
    const GLboolean v = gl_.IsEnabled(e.first);
    add(concat({"enabled ", e.second}), &v, 1);
  }
  void indexedIntegers(std::pair<GLenum, const char*> e, GLint count, int values = 1) {
    for (GLint i = 0; i < count; ++i) {
      std::array<GLint64, 4> v{};
      gl_.GetInteger64i_v(e.first, GLuint(i), v.data());
      add(indexed(e.second, i), v.data(), values);
    }
  }
  void indexedFloats(std::pair<GLenum, const char*> e, GLint count, int values) {
    for (GLint i = 0; i < count; ++i) {
      std::array<GLfloat, 4> v{};
      gl_.GetFloati_v(e.first, GLuint(i), v.data());
      add(indexed(e.second, i), v.data(), values);
    }
  }
  void indexedBooleans(std::pair<GLenum, const char*> e, GLint count, int values) {
    for (GLint i = 0; i < count; ++i) {
      std::array<GLboolean, 4> v{};
      gl_.GetBooleani_v(e.first, GLuint(i), v.data());
      add(indexed(e.second, i), v.data(), values);
    }
  }
  void indexedEnabled(std::pair<GLenum, const char*> e, GLint count) {
    for (GLint i = 0; i < count; ++i) {
      const GLboolean v = gl_.IsEnabledi(e.first, GLuint(i));
      add(indexed(concat({"enabled ", e.second}), i), &v, 1);
    }
  }

  template <class T>
  void add(const std::string& name, const T* values, int count) {
    GlStateEntry entry{name, {}};
    for (int i = 0; i < count; ++i) entry.values.push_back(double(values[i]));
    entries_.push_back(std::move(entry));
  }

 private:
  static std::string indexed(std::string_view name, GLint i) {
    return concat({name, "[", std::to_string(i), "]"});
  }

  const GladGLContext& gl_;
  GlStateSnapshot entries_;
};

void readCapabilities(Collector& c, GLint drawBuffers, GLint viewports) {
  for (auto e : {DERMIS_NAMED(GL_DEPTH_TEST),
                 DERMIS_NAMED(GL_STENCIL_TEST),
                 DERMIS_NAMED(GL_CULL_FACE),
                 DERMIS_NAMED(GL_POLYGON_OFFSET_FILL),
                 DERMIS_NAMED(GL_POLYGON_OFFSET_LINE),
                 DERMIS_NAMED(GL_POLYGON_OFFSET_POINT),
                 DERMIS_NAMED(GL_PRIMITIVE_RESTART),
                 DERMIS_NAMED(GL_PRIMITIVE_RESTART_FIXED_INDEX),
                 DERMIS_NAMED(GL_DEPTH_CLAMP),
                 DERMIS_NAMED(GL_FRAMEBUFFER_SRGB),
                 DERMIS_NAMED(GL_RASTERIZER_DISCARD),
                 DERMIS_NAMED(GL_COLOR_LOGIC_OP),
                 DERMIS_NAMED(GL_SAMPLE_ALPHA_TO_COVERAGE),
                 DERMIS_NAMED(GL_SAMPLE_ALPHA_TO_ONE),
                 DERMIS_NAMED(GL_SAMPLE_COVERAGE),
                 DERMIS_NAMED(GL_SAMPLE_MASK),
                 DERMIS_NAMED(GL_SAMPLE_SHADING),
                 DERMIS_NAMED(GL_MULTISAMPLE),
                 DERMIS_NAMED(GL_DITHER),
                 DERMIS_NAMED(GL_LINE_SMOOTH),
                 DERMIS_NAMED(GL_POLYGON_SMOOTH),
                 DERMIS_NAMED(GL_PROGRAM_POINT_SIZE),
                 DERMIS_NAMED(GL_TEXTURE_CUBE_MAP_SEAMLESS),
                 DERMIS_NAMED(GL_CLIP_DISTANCE0),
                 DERMIS_NAMED(GL_CLIP_DISTANCE1),
                 DERMIS_NAMED(GL_CLIP_DISTANCE2),
                 DERMIS_NAMED(GL_CLIP_DISTANCE3),
                 DERMIS_NAMED(GL_CLIP_DISTANCE4),
                 DERMIS_NAMED(GL_CLIP_DISTANCE5),
                 DERMIS_NAMED(GL_CLIP_DISTANCE6),
                 DERMIS_NAMED(GL_CLIP_DISTANCE7),
                 DERMIS_NAMED(GL_DEBUG_OUTPUT),
                 DERMIS_NAMED(GL_DEBUG_OUTPUT_SYNCHRONOUS)})
    c.enabled(e);
  c.indexedEnabled(DERMIS_NAMED(GL_BLEND), drawBuffers);
  c.indexedEnabled(DERMIS_NAMED(GL_SCISSOR_TEST), viewports);
}

void readFixedFunction(Collector& c, GLint drawBuffers, GLint viewports) {
  for (auto e : {DERMIS_NAMED(GL_BLEND_SRC_RGB), DERMIS_NAMED(GL_BLEND_DST_RGB),
                 DERMIS_NAMED(GL_BLEND_SRC_ALPHA), DERMIS_NAMED(GL_BLEND_DST_ALPHA),
                 DERMIS_NAMED(GL_BLEND_EQUATION_RGB), DERMIS_NAMED(GL_BLEND_EQUATION_ALPHA)})
    c.indexedIntegers(e, drawBuffers);
  c.indexedBooleans(DERMIS_NAMED(GL_COLOR_WRITEMASK), drawBuffers, 4);
  c.floats(DERMIS_NAMED(GL_BLEND_COLOR), 4);
  c.integers(DERMIS_NAMED(GL_LOGIC_OP_MODE));

  c.integers(DERMIS_NAMED(GL_DEPTH_FUNC));
  c.booleans(DERMIS_NAMED(GL_DEPTH_WRITEMASK));
  c.floats(DERMIS_NAMED(GL_DEPTH_CLEAR_VALUE));
  for (auto e :
       {DERMIS_NAMED(GL_STENCIL_FUNC), DERMIS_NAMED(GL_STENCIL_REF), DERMIS_NAMED(GL_STENCIL_VALUE_MASK),
        DERMIS_NAMED(GL_STENCIL_FAIL), DERMIS_NAMED(GL_STENCIL_PASS_DEPTH_FAIL),
        DERMIS_NAMED(GL_STENCIL_PASS_DEPTH_PASS), DERMIS_NAMED(GL_STENCIL_WRITEMASK),
        DERMIS_NAMED(GL_STENCIL_BACK_FUNC), DERMIS_NAMED(GL_STENCIL_BACK_REF),
        DERMIS_NAMED(GL_STENCIL_BACK_VALUE_MASK), DERMIS_NAMED(GL_STENCIL_BACK_FAIL),
        DERMIS_NAMED(GL_STENCIL_BACK_PASS_DEPTH_FAIL), DERMIS_NAMED(GL_STENCIL_BACK_PASS_DEPTH_PASS),
        DERMIS_NAMED(GL_STENCIL_BACK_WRITEMASK), DERMIS_NAMED(GL_STENCIL_CLEAR_VALUE)})
    c.integers(e);

  c.integers(DERMIS_NAMED(GL_CULL_FACE_MODE));
  c.integers(DERMIS_NAMED(GL_FRONT_FACE));
  c.integers(DERMIS_NAMED(GL_POLYGON_MODE), 2);
  c.floats(DERMIS_NAMED(GL_POLYGON_OFFSET_FACTOR));
  c.floats(DERMIS_NAMED(GL_POLYGON_OFFSET_UNITS));
  c.floats(DERMIS_NAMED(GL_LINE_WIDTH));
  c.floats(DERMIS_NAMED(GL_POINT_SIZE));
  c.integers(DERMIS_NAMED(GL_PROVOKING_VERTEX));
  c.integers(DERMIS_NAMED(GL_PRIMITIVE_RESTART_INDEX));
  c.integers(DERMIS_NAMED(GL_PATCH_VERTICES));
  c.integers(DERMIS_NAMED(GL_CLIP_ORIGIN));
  c.integers(DERMIS_NAMED(GL_CLIP_DEPTH_MODE));

  c.floats(DERMIS_NAMED(GL_SAMPLE_COVERAGE_VALUE));
  c.booleans(DERMIS_NAMED(GL_SAMPLE_COVERAGE_INVERT));
  c.indexedIntegers(DERMIS_NAMED(GL_SAMPLE_MASK_VALUE), 1);
  c.floats(DERMIS_NAMED(GL_MIN_SAMPLE_SHADING_VALUE));

  c.indexedFloats(DERMIS_NAMED(GL_VIEWPORT), viewports, 4);
  c.indexedFloats(DERMIS_NAMED(GL_DEPTH_RANGE), viewports, 2);
  c.indexedIntegers(DERMIS_NAMED(GL_SCISSOR_BOX), viewports, 4);
  c.floats(DERMIS_NAMED(GL_COLOR_CLEAR_VALUE), 4);

  for (auto e : {DERMIS_NAMED(GL_LINE_SMOOTH_HINT), DERMIS_NAMED(GL_POLYGON_SMOOTH_HINT),
                 DERMIS_NAMED(GL_TEXTURE_COMPRESSION_HINT), DERMIS_NAMED(GL_FRAGMENT_SHADER_DERIVATIVE_HINT)})
    c.integers(e);
}

void readPixelStore(Collector& c) {
  for (auto e : {DERMIS_NAMED(GL_PACK_SWAP_BYTES),
                 DERMIS_NAMED(GL_PACK_LSB_FIRST),
                 DERMIS_NAMED(GL_PACK_ROW_LENGTH),
                 DERMIS_NAMED(GL_PACK_IMAGE_HEIGHT),
                 DERMIS_NAMED(GL_PACK_SKIP_ROWS),
                 DERMIS_NAMED(GL_PACK_SKIP_PIXELS),
                 DERMIS_NAMED(GL_PACK_SKIP_IMAGES),
                 DERMIS_NAMED(GL_PACK_ALIGNMENT),
                 DERMIS_NAMED(GL_PACK_COMPRESSED_BLOCK_WIDTH),
                 DERMIS_NAMED(GL_PACK_COMPRESSED_BLOCK_HEIGHT),
                 DERMIS_NAMED(GL_PACK_COMPRESSED_BLOCK_DEPTH),
                 DERMIS_NAMED(GL_PACK_COMPRESSED_BLOCK_SIZE),
                 DERMIS_NAMED(GL_UNPACK_SWAP_BYTES),
                 DERMIS_NAMED(GL_UNPACK_LSB_FIRST),
                 DERMIS_NAMED(GL_UNPACK_ROW_LENGTH),
                 DERMIS_NAMED(GL_UNPACK_IMAGE_HEIGHT),
                 DERMIS_NAMED(GL_UNPACK_SKIP_ROWS),
                 DERMIS_NAMED(GL_UNPACK_SKIP_PIXELS),
                 DERMIS_NAMED(GL_UNPACK_SKIP_IMAGES),
                 DERMIS_NAMED(GL_UNPACK_ALIGNMENT),
                 DERMIS_NAMED(GL_UNPACK_COMPRESSED_BLOCK_WIDTH),
                 DERMIS_NAMED(GL_UNPACK_COMPRESSED_BLOCK_HEIGHT),
                 DERMIS_NAMED(GL_UNPACK_COMPRESSED_BLOCK_DEPTH),
                 DERMIS_NAMED(GL_UNPACK_COMPRESSED_BLOCK_SIZE)})
    c.integers(e);
}

void readBindings(const GladGLContext& gl, Collector& c) {
  for (auto e : {DERMIS_NAMED(GL_CURRENT_PROGRAM),
                 DERMIS_NAMED(GL_PROGRAM_PIPELINE_BINDING),
                 DERMIS_NAMED(GL_VERTEX_ARRAY_BINDING),
                 DERMIS_NAMED(GL_ACTIVE_TEXTURE),
                 DERMIS_NAMED(GL_ARRAY_BUFFER_BINDING),
                 DERMIS_NAMED(GL_UNIFORM_BUFFER_BINDING),
                 DERMIS_NAMED(GL_SHADER_STORAGE_BUFFER_BINDING),
                 DERMIS_NAMED(GL_ATOMIC_COUNTER_BUFFER_BINDING),
                 DERMIS_NAMED(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING),
                 DERMIS_NAMED(GL_PIXEL_PACK_BUFFER_BINDING),
                 DERMIS_NAMED(GL_PIXEL_UNPACK_BUFFER_BINDING),
                 DERMIS_NAMED(GL_COPY_READ_BUFFER_BINDING),
                 DERMIS_NAMED(GL_COPY_WRITE_BUFFER_BINDING),
                 DERMIS_NAMED(GL_DRAW_INDIRECT_BUFFER_BINDING),
                 DERMIS_NAMED(GL_DISPATCH_INDIRECT_BUFFER_BINDING),
                 DERMIS_NAMED(GL_QUERY_BUFFER_BINDING),
                 DERMIS_NAMED(GL_RENDERBUFFER_BINDING),
                 DERMIS_NAMED(GL_TRANSFORM_FEEDBACK_BINDING),
                 DERMIS_NAMED(GL_DRAW_FRAMEBUFFER_BINDING),
                 DERMIS_NAMED(GL_READ_FRAMEBUFFER_BINDING),
                 DERMIS_NAMED(GL_READ_BUFFER),
                 DERMIS_NAMED(GL_DEBUG_GROUP_STACK_DEPTH)})
    c.integers(e);
  const GLint drawBuffers = c.limit(GL_MAX_DRAW_BUFFERS);
  for (GLint i = 0; i < drawBuffers; ++i)
    c.integers({GLenum(GL_DRAW_BUFFER0 + i), "GL_DRAW_BUFFER"}, 1, concat({"[", std::to_string(i), "] "}));

  // Indexed buffer bindings: name, start and size of every binding point.
  const std::array<std::array<std::pair<GLenum, const char*>, 3>, 4> indexed = {{
      {DERMIS_NAMED(GL_UNIFORM_BUFFER_BINDING), DERMIS_NAMED(GL_UNIFORM_BUFFER_START),
       DERMIS_NAMED(GL_UNIFORM_BUFFER_SIZE)},
      {DERMIS_NAMED(GL_SHADER_STORAGE_BUFFER_BINDING), DERMIS_NAMED(GL_SHADER_STORAGE_BUFFER_START),
       DERMIS_NAMED(GL_SHADER_STORAGE_BUFFER_SIZE)},
      {DERMIS_NAMED(GL_ATOMIC_COUNTER_BUFFER_BINDING), DERMIS_NAMED(GL_ATOMIC_COUNTER_BUFFER_START),
       DERMIS_NAMED(GL_ATOMIC_COUNTER_BUFFER_SIZE)},
      {DERMIS_NAMED(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING), DERMIS_NAMED(GL_TRANSFORM_FEEDBACK_BUFFER_START),
       DERMIS_NAMED(GL_TRANSFORM_FEEDBACK_BUFFER_SIZE)},
  }};
  const std::array<GLint, 4> counts = {
      c.limit(GL_MAX_UNIFORM_BUFFER_BINDINGS), c.limit(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS),
      c.limit(GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS), c.limit(GL_MAX_TRANSFORM_FEEDBACK_BUFFERS)};
  for (size_t k = 0; k < indexed.size(); ++k)
    for (auto e : indexed[k]) c.indexedIntegers(e, counts[k]);

  // The bound vertex array's element buffer and vertex buffer bindings (vertex array 0 has none in core).
  GLint vertexArray = 0;
  gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
  if (vertexArray != 0) {
    c.integers(DERMIS_NAMED(GL_ELEMENT_ARRAY_BUFFER_BINDING));
    const GLint bindings = c.limit(GL_MAX_VERTEX_ATTRIB_BINDINGS);
    for (auto e : {DERMIS_NAMED(GL_VERTEX_BINDING_BUFFER), DERMIS_NAMED(GL_VERTEX_BINDING_OFFSET),
                   DERMIS_NAMED(GL_VERTEX_BINDING_STRIDE)})
      c.indexedIntegers(e, bindings);
  }

  // Image units.
  const GLint imageUnits = c.limit(GL_MAX_IMAGE_UNITS);
  for (auto e : {DERMIS_NAMED(GL_IMAGE_BINDING_NAME), DERMIS_NAMED(GL_IMAGE_BINDING_LEVEL),
                 DERMIS_NAMED(GL_IMAGE_BINDING_LAYERED), DERMIS_NAMED(GL_IMAGE_BINDING_LAYER),
                 DERMIS_NAMED(GL_IMAGE_BINDING_ACCESS), DERMIS_NAMED(GL_IMAGE_BINDING_FORMAT)})
    c.indexedIntegers(e, imageUnits);

  // Texture units: each target's binding and the sampler, read through the unit selector.
  GLint active = 0;
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  const GLint units = c.limit(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  for (GLint unit = 0; unit < units; ++unit) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    const std::string prefix = concat({"unit ", std::to_string(unit), " "});
    for (auto e : {DERMIS_NAMED(GL_TEXTURE_BINDING_1D), DERMIS_NAMED(GL_TEXTURE_BINDING_2D),
                   DERMIS_NAMED(GL_TEXTURE_BINDING_3D), DERMIS_NAMED(GL_TEXTURE_BINDING_1D_ARRAY),
                   DERMIS_NAMED(GL_TEXTURE_BINDING_2D_ARRAY), DERMIS_NAMED(GL_TEXTURE_BINDING_RECTANGLE),
                   DERMIS_NAMED(GL_TEXTURE_BINDING_CUBE_MAP), DERMIS_NAMED(GL_TEXTURE_BINDING_CUBE_MAP_ARRAY),
                   DERMIS_NAMED(GL_TEXTURE_BINDING_BUFFER), DERMIS_NAMED(GL_TEXTURE_BINDING_2D_MULTISAMPLE),
                   DERMIS_NAMED(GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY), DERMIS_NAMED(GL_SAMPLER_BINDING)})
      c.integers(e, 1, prefix);
  }
  gl.ActiveTexture(GLenum(active));
}

// The compatibility profile's state, for contexts that have it. The loader is generated for the core
// profile, so the enums (values from the Khronos registry) and the two texture-environment queries are
// declared here.
struct CompatibilityQueries {
  void(GLAD_API_PTR* GetTexEnvfv)(GLenum target, GLenum name, GLfloat* values) = nullptr;
  void(GLAD_API_PTR* GetTexEnviv)(GLenum target, GLenum name, GLint* values) = nullptr;
};

#define DERMIS_COMPAT(name, value) std::pair<GLenum, const char*>(value, #name)

void readCompatibilityGlobals(Collector& c) {
  for (auto e : {DERMIS_COMPAT(GL_ALPHA_TEST, 0x0BC0), DERMIS_COMPAT(GL_POLYGON_STIPPLE, 0x0B42),
                 DERMIS_COMPAT(GL_LINE_STIPPLE, 0x0B24), DERMIS_COMPAT(GL_POINT_SMOOTH, 0x0B10),
                 DERMIS_COMPAT(GL_POINT_SPRITE, 0x8861), DERMIS_COMPAT(GL_LIGHTING, 0x0B50),
                 DERMIS_COMPAT(GL_LIGHT0, 0x4000), DERMIS_COMPAT(GL_FOG, 0x0B60),
                 DERMIS_COMPAT(GL_COLOR_MATERIAL, 0x0B57), DERMIS_COMPAT(GL_NORMALIZE, 0x0BA1),
                 DERMIS_COMPAT(GL_COLOR_SUM, 0x8458), DERMIS_COMPAT(GL_VERTEX_PROGRAM_TWO_SIDE, 0x8643)})
    c.enabled(e);
  for (auto e :
       {DERMIS_COMPAT(GL_ALPHA_TEST_FUNC, 0x0BC1), DERMIS_COMPAT(GL_CLAMP_VERTEX_COLOR, 0x891A),
        DERMIS_COMPAT(GL_CLAMP_FRAGMENT_COLOR, 0x891B), DERMIS_COMPAT(GL_SHADE_MODEL, 0x0B54),
        DERMIS_COMPAT(GL_FOG_MODE, 0x0B65), DERMIS_COMPAT(GL_MATRIX_MODE, 0x0BA0),
        DERMIS_COMPAT(GL_LINE_STIPPLE_PATTERN, 0x0B25), DERMIS_COMPAT(GL_LINE_STIPPLE_REPEAT, 0x0B26)})
    c.integers(e);
  for (auto e : {DERMIS_COMPAT(GL_ALPHA_TEST_REF, 0x0BC2), DERMIS_COMPAT(GL_FOG_DENSITY, 0x0B62),
                 DERMIS_COMPAT(GL_MAP_COLOR, 0x0D10), DERMIS_COMPAT(GL_RED_SCALE, 0x0D14),
                 DERMIS_COMPAT(GL_RED_BIAS, 0x0D15), DERMIS_COMPAT(GL_GREEN_SCALE, 0x0D18),
                 DERMIS_COMPAT(GL_GREEN_BIAS, 0x0D19), DERMIS_COMPAT(GL_BLUE_SCALE, 0x0D1A),
                 DERMIS_COMPAT(GL_BLUE_BIAS, 0x0D1B), DERMIS_COMPAT(GL_ALPHA_SCALE, 0x0D1C),
                 DERMIS_COMPAT(GL_ALPHA_BIAS, 0x0D1D), DERMIS_COMPAT(GL_DEPTH_SCALE, 0x0D1E),
                 DERMIS_COMPAT(GL_DEPTH_BIAS, 0x0D1F)})
    c.floats(e);
  for (auto e : {DERMIS_COMPAT(GL_FOG_COLOR, 0x0B66), DERMIS_COMPAT(GL_LIGHT_MODEL_AMBIENT, 0x0B53),
                 DERMIS_COMPAT(GL_CURRENT_COLOR, 0x0B00)})
    c.floats(e, 4);
}

// Per texture unit: the LOD bias (every unit), and the fixed-function enables and environment mode (the
// units fixed-function texturing has, GL_MAX_TEXTURE_UNITS).
void readCompatibilityUnits(const GladGLContext& gl, const CompatibilityQueries& q, Collector& c) {
  GLint active = 0;
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  const GLint units = c.limit(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  const GLint fixedUnits = c.limit(0x84E2 /* GL_MAX_TEXTURE_UNITS */);
  for (GLint unit = 0; unit < units; ++unit) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    const std::string prefix = concat({"unit ", std::to_string(unit), " "});
    GLfloat bias = 0.0f;
    q.GetTexEnvfv(0x8500 /* GL_TEXTURE_FILTER_CONTROL */, GL_TEXTURE_LOD_BIAS, &bias);
    c.add(concat({prefix, "GL_TEXTURE_FILTER_CONTROL GL_TEXTURE_LOD_BIAS"}), &bias, 1);
    if (unit >= fixedUnits) continue;
    for (auto e : {DERMIS_NAMED(GL_TEXTURE_1D), DERMIS_NAMED(GL_TEXTURE_2D), DERMIS_NAMED(GL_TEXTURE_3D),
                   DERMIS_NAMED(GL_TEXTURE_CUBE_MAP), DERMIS_NAMED(GL_TEXTURE_RECTANGLE)})
      c.enabled({e.first, concat({prefix, e.second}).c_str()});
    GLint mode = 0;
    q.GetTexEnviv(0x2300 /* GL_TEXTURE_ENV */, 0x2200 /* GL_TEXTURE_ENV_MODE */, &mode);
    c.add(concat({prefix, "GL_TEXTURE_ENV_MODE"}), &mode, 1);
  }
  gl.ActiveTexture(GLenum(active));
}

bool isCompatibilityProfile(const GladGLContext& gl) {
  GLint mask = 0;
  gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  return (mask & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT) != 0;
}

}  // namespace

struct GlStateReader::Impl {
  GladGLContext gl{};
  CompatibilityQueries compatibility;  // null functions on a core context
};

GlStateReader::GlStateReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlStateReader::~GlStateReader() = default;
GlStateReader::GlStateReader(GlStateReader&&) noexcept = default;
GlStateReader& GlStateReader::operator=(GlStateReader&&) noexcept = default;

Result<GlStateReader> GlStateReader::create(rhi::gl::GetProcAddressFn getProcAddress) {
  if (!getProcAddress)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlHostLoader,
                     "GlStateReader::create: getProcAddress is null");
  auto impl = std::make_unique<Impl>();
  if (!gladLoadGLContextUserPtr(&impl->gl, &loadFunction, &getProcAddress) || !impl->gl.GetInteger64i_v ||
      !impl->gl.IsEnabledi || !impl->gl.GetFloati_v || !impl->gl.GetBooleani_v || !impl->gl.ActiveTexture ||
      !impl->gl.GetInteger64v)
    return makeError(ErrorCode::Unsupported, MessageId::GlHostLoader,
                     "GlStateReader::create: could not load OpenGL 4.5 queries (is a context current?)");
  if (isCompatibilityProfile(impl->gl)) {
    CompatibilityQueries& q = impl->compatibility;
    q.GetTexEnvfv = reinterpret_cast<decltype(q.GetTexEnvfv)>(getProcAddress("glGetTexEnvfv"));
    q.GetTexEnviv = reinterpret_cast<decltype(q.GetTexEnviv)>(getProcAddress("glGetTexEnviv"));
    if (!q.GetTexEnvfv || !q.GetTexEnviv)
      return makeError(ErrorCode::Unsupported, MessageId::GlHostLoader,
                       "GlStateReader::create: a compatibility-profile context without glGetTexEnv*");
  }
  return GlStateReader(std::move(impl));
}

GlStateSnapshot GlStateReader::read() const {
  const GladGLContext& gl = impl_->gl;
  Collector c(gl);
  const GLint drawBuffers = c.limit(GL_MAX_DRAW_BUFFERS);
  const GLint viewports = c.limit(GL_MAX_VIEWPORTS);
  readCapabilities(c, drawBuffers, viewports);
  readFixedFunction(c, drawBuffers, viewports);
  readPixelStore(c);
  readBindings(gl, c);
  c.integers(DERMIS_NAMED(GL_CLAMP_READ_COLOR));
  if (impl_->compatibility.GetTexEnvfv) {
    readCompatibilityGlobals(c);
    readCompatibilityUnits(gl, impl_->compatibility, c);
  }
  return c.take();
}

std::vector<std::string> differences(const GlStateSnapshot& before, const GlStateSnapshot& after) {
  std::map<std::string, const GlStateEntry*> later;
  for (const GlStateEntry& entry : after) later.emplace(entry.name, &entry);
  std::vector<std::string> out;
  for (const GlStateEntry& entry : before) {
    auto it = later.find(entry.name);
    const std::vector<double> now = it == later.end() ? std::vector<double>{} : it->second->values;
    if (now != entry.values)
      out.push_back(concat({entry.name, ": ", formatValues(entry.values), " -> ", formatValues(now)}));
    if (it != later.end()) later.erase(it);
  }
  for (const auto& [name, entry] : later)
    out.push_back(concat({name, ": (absent) -> ", formatValues(entry->values)}));
  return out;
}

}  // namespace dermis::gl
