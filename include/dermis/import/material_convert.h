// From the imported material (dermis/import/material.h, dermis::image pixels) to the core Material the
// renderer takes (dermis/material.h, plain vectors). Part of dermis::import.
#pragma once

#include "dermis/import/material.h"
#include "dermis/material.h"
#include "dermis/result.h"

namespace dermis::import {

// Copies the scalars and converts each loaded map, rows as they are (image row 0 is v = 0 for glTF's top-left
// UV origin, and for the Lee Perry-Smith head once imported with ImportOptions::flipUvOrigin):
//  - base colour: 8-bit sRGB-encoded RGBA, rounded (grey replicated to RGB, missing alpha 255);
//  - specular: the first channel becomes the intensity (red), the exponent scale (green) is 255;
//  - normal: RGB (n + 1) / 2 becomes vectors in [-1, 1] (a two-channel map gets z = sqrt(1 - x^2 - y^2)) with
//    NormalGreen::MinusV, glTF's green-up-the-image convention (see MaterialDesc::normal); the plugin encodes
//    them;
//  - blur size: the first channel.
// doubleSided becomes Material::doubleSided. A map that is present but
// was not loaded (ImportOptions::loadTextures off) is a MaterialInvalid error naming it, as is a map whose
// pixels do not match its extents or that has too few channels.
struct ConvertOptions {
  // Store the tangent-space normal map as BC5 (RGTC2) blocks with a full mip chain, compressed here on the
  // CPU (half the memory of RG8; z is rebuilt in the shader). Off: hand the vectors over and let the plugin
  // upload RG8. Maps whose sides are not multiples of 4 always take the RG8 route.
  bool compressNormalMap = true;
};

Result<Material> toCoreMaterial(const MaterialDesc& desc, const ConvertOptions& options = {});

}  // namespace dermis::import
