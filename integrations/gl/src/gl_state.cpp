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

}  // namespace

struct GlStateReader::Impl {
  GladGLContext gl{};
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
