// Welding the glTF vertex soup into the control cage: glTF splits vertices wherever any attribute differs (UV
// seams, hard normals); subdivision needs the connected surface, with UVs face-varying so seams stay seams.
#pragma once

#include "dermis/mesh.h"
#include "dermis/result.h"
#include "errors.h"
#include "mesh_import.h"

namespace dermis::import::detail {

// Vertices weld when position (exactly, -0 == +0), joints and weights are equal; unreferenced vertices are
// dropped and welded vertices keep the order of their first glTF copy. UVs become face-varying values, one
// per distinct (welded vertex, UV) pair. Normals are the renormalised sum of the glTF copies' normals, or
// area-weighted normals of the welded cage where the mesh has none or the copies cancel out. Triangles that
// weld down to a repeated vertex are dropped with a warning. The result passes validate(ControlMesh).
Result<ControlMesh> weld(const MeshSoup& soup, Warnings& warnings);

}  // namespace dermis::import::detail
