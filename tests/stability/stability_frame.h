// Whole frames for the stability cases: a Renderer on the suite's device records one frame of one character
// (posing, shadow map, texture-space lighting, dilation, blur, final pass), and every intermediate texture it
// produced is read back, together with the final image.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/readback.h"
#include "dermis/renderer.h"

namespace dermis::stability {

struct FrameCase {
  CharacterDesc character;
  std::vector<glm::mat4> jointMatrices;  // for a skinned character
  Camera camera;
  std::vector<Light> lights;
  RenderSettings settings;
  uint32_t imageSize = 128;  // the final image is imageSize^2, RGBA16F (RGBA8_SRGB with toneMap)
  // false: the light, dilated and blurred textures are not read back (an 8192^2 light texture would be 1 GiB
  // of floats); `inspect` can look at them on the device instead.
  bool readLightTextures = true;
  // Called after the frame completed, while the renderer and its textures still exist.
  std::function<Status(Renderer&, CharacterId)> inspect;
};

struct FrameOutputs {
  TexturePixels light;    // empty without readLightTextures
  TexturePixels dilated;  // empty with dilation off or without readLightTextures
  TexturePixels blurred;  // empty with blur off or without readLightTextures
  TexturePixels color;    // the final image, row 0 at the bottom
};

// Records, submits and reads back one frame. The light texture and the final target are poisoned (-7, never
// written by a pass from these inputs) beforehand, so a texel a pass skipped shows. Errors from any step are
// returned as they came.
Result<FrameOutputs> renderFrame(rhi::Device& device, const FrameCase& frame);

// A camera at `eye` looking at `target` (+Y up unless the view runs along Y), perspective with clip depth
// [0, 1], near and far planes scaled with the distance.
Camera lookAtCamera(const glm::vec3& eye, const glm::vec3& target, float verticalFovDegrees = 40.0f);

// A flat square of side 2 * halfSize in the z = 0 plane facing +Z, one quad, UVs spanning [uvMin, uvMax].
ControlMesh planeCage(float halfSize, glm::vec2 uvMin = glm::vec2(0.125f),
                      glm::vec2 uvMax = glm::vec2(0.875f));

// A directional light at `degrees` from +Z (tilted towards +X), intensity `intensity`, white.
Light directionalAt(double degrees, float intensity = 1.0f, bool castsShadows = false);

}  // namespace dermis::stability
