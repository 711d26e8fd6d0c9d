// The key light: the first light that casts shadows. The one place this is decided; the frame facts, the
// texture-space lighting and the final pass's direct lighting all ask here.
#pragma once

#include <span>

#include "dermis/lights.h"

namespace dermis {

// Index of the key light in `lights`, or -1 when none casts shadows.
inline int keyLightIndex(std::span<const Light> lights) {
  for (size_t i = 0; i < lights.size(); ++i)
    if (lights[i].castsShadows) return int(i);
  return -1;
}

}  // namespace dermis
