// Vertices as compute passes see them: 12 floats each (position 3, normal 3, uv 2, tangent 4), the layout of
// dermis::gpu::Vertex and of the vertex buffer the raster passes read. Declare the buffer as `float data[]` and
// use these accessors; std430 would pad a vec3 member to 16 bytes.
#ifndef DERMIS_VERTEX_BUFFER_GLSL
#define DERMIS_VERTEX_BUFFER_GLSL

// DERMIS_VERTEX_FLOATS and the DERMIS_OFFSET_* float offsets.
#include "include/dermis/shared/constants.h"

#define DERMIS_READ_VEC3(buf, i, offset) \
  vec3(buf[(i) * DERMIS_VERTEX_FLOATS + (offset)], buf[(i) * DERMIS_VERTEX_FLOATS + (offset) + 1], buf[(i) * DERMIS_VERTEX_FLOATS + (offset) + 2])
#define DERMIS_WRITE_VEC3(buf, i, offset, v)          \
  buf[(i) * DERMIS_VERTEX_FLOATS + (offset)] = (v).x;     \
  buf[(i) * DERMIS_VERTEX_FLOATS + (offset) + 1] = (v).y; \
  buf[(i) * DERMIS_VERTEX_FLOATS + (offset) + 2] = (v).z

#endif
