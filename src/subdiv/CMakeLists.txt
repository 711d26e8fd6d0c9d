# OpenSubdiv refinement and tangent frames, compiled into the core library (dermis::dermis). OpenSubdiv stays a
# private dependency: no OpenSubdiv type appears in include/dermis.

target_sources(dermis PRIVATE
  crease_normals.cpp
  evaluate.cpp
  face_varying.cpp
  limit.cpp
  locations.cpp
  patches.cpp
  refine.cpp
  render_topology.cpp
  stencils.cpp
  topology_factory.cpp
  topology_validation.cpp
  ../model/tangents.cpp)
target_link_libraries(dermis PRIVATE dermis_opensubdiv)
