// The embedded default scene: Dermis's own head-like control cage with procedural textures, needing no file.
#pragma once

#include <vector>

#include "dermis/lights.h"
#include "dermis/material.h"
#include "dermis/mesh.h"

namespace dermis {

// A coarse head-and-neck quad cage (triangles at the crown), about 0.24 units tall with +Y up and the face
// towards +Z, with a cylindrical UV unwrap whose seam runs down the back of the head. Meant to be refined by
// subdivision; at level 0 it is already a usable faceted mesh.
ControlMesh makeDefaultHeadCage();

// A key light from the upper front right, a dimmer fill from the left and a rim light from behind.
std::vector<Light> makeDefaultLights();

// The default head's procedural skin material, every map `size` x `size` (clamped to 16..4096) in the cage's
// UV layout: a light skin tone with subtle mottling, redder cheeks, nose and ears, brows and lips; a specular
// map brighter and glossier on the lips, nose and forehead; a fine pore-and-wrinkle normal map (vectors, so
// the plugin encodes it as RG8; pores are about 3 texels apart at any size); and a blur-size map wider at
// the ears and nose.
Material makeDefaultHeadMaterial(uint32_t size = 512);

}  // namespace dermis
