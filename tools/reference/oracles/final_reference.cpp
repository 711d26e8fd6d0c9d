#include "final_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dermis::test {
namespace {

glm::dvec3 normalizeOr(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double length = glm::length(v);
  return length > 1e-10 ? v / length : fallback;
}

int texelIndex(int i, uint32_t size, Wrap wrap) {
  const int n = int(size);
  return wrap == Wrap::Repeat ? ((i % n) + n) % n : std::clamp(i, 0, n - 1);
}

double luminance(const glm::dvec3& c) {
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

// lights.glsl: direction towards the light and the radiance arriving.
void incidence(const Light& light, const glm::dvec3& position, glm::dvec3& toLight, glm::dvec3& incident) {
  incident = glm::dvec3(light.color) * double(light.intensity);
  if (light.type == LightType::Point) {
    const glm::dvec3 d = glm::dvec3(light.position) - position;
    const double distanceSquared = std::max(glm::dot(d, d), 1e-8);
    toLight = d / std::sqrt(distanceSquared);
    incident /= distanceSquared;
  } else {
    toLight = glm::normalize(glm::dvec3(light.direction));
  }
}

// normal_map.glsl.
glm::dvec3 tangentSpaceNormal(const glm::dvec2& encoded, double scale, double greenSign) {
  const glm::dvec2 xy = encoded * 2.0 - 1.0;
  const glm::dvec3 n =
      normalizeOr(glm::dvec3(xy, std::sqrt(std::max(0.0, 1.0 - glm::dot(xy, xy)))), {0, 0, 1});
  return normalizeOr(glm::dvec3(n.x * scale, n.y * scale * greenSign, n.z), {0, 0, 1});
}

glm::dvec3 tangentToWorld(const glm::dvec3& ts, const glm::dvec3& normal, const glm::dvec4& tangent) {
  glm::dvec3 t = glm::dvec3(tangent) - normal * glm::dot(normal, glm::dvec3(tangent));
  if (!(glm::dot(t, t) > 1e-20)) return normal;
  t = glm::normalize(t);
  const glm::dvec3 b = (tangent.w < 0.0 ? -1.0 : 1.0) * glm::cross(normal, t);
  return normalizeOr(t * ts.x + b * ts.y + normal * ts.z, normal);
}

struct Surface {
  glm::dvec3 position, normal;
  glm::dvec2 uv;
  glm::dvec4 tangent;
};

glm::dvec3 shade(const RefScene& scene, const Surface& s) {
  const RefMaterial& material = *scene.material;
  const glm::dvec3 irradiance = glm::dvec3(sampleBilinear(*scene.light, s.uv));
  glm::dvec3 color =
      glm::dvec3(sampleBilinear(material.baseColor, s.uv) * material.baseColorFactor) * irradiance;
  if (scene.specular) {
    glm::dvec3 normal = normalizeOr(s.normal, {0, 0, 1});
    if (scene.normalMap) {
      const glm::dvec2 encoded = glm::dvec2(sampleBilinear(material.normal, s.uv));
      normal = tangentToWorld(tangentSpaceNormal(encoded, material.normalScale, material.greenSign), normal,
                              s.tangent);
    }
    const glm::dvec2 scale = glm::dvec2(sampleBilinear(material.specular, s.uv));
    const double exponent = std::max(1.0, material.specularExponent * scale.y);
    const glm::dvec3 toView = normalizeOr(scene.camera - s.position, normal);
    const size_t count = std::min<size_t>(scene.lights.size(), kMaxLights);
    int key = -1;
    for (size_t i = 0; i < count && key < 0; ++i)
      if (scene.lights[i].castsShadows) key = int(i);
    const double shadow = std::pow(std::clamp(luminance(irradiance), 0.0, 1.0), 2.0);
    glm::dvec3 specular(0.0);
    for (size_t i = 0; i < count; ++i) {
      glm::dvec3 toLight, incident;
      incidence(scene.lights[i], s.position, toLight, incident);
      const double nDotL = std::max(glm::dot(normal, toLight), 0.0);
      const glm::dvec3 halfway = normalizeOr(toLight + toView, normal);
      const double nDotH = std::max(glm::dot(normal, halfway), 0.0);
      const glm::dvec3 light = incident * (nDotL * (exponent + 8.0) / 8.0 * std::pow(nDotH, exponent));
      specular += int(i) == key ? light * shadow : light;
    }
    color += material.specularIntensity * scale.x * specular;
  }
  return scene.toneMap ? acesFit(color * scene.exposure) : color;
}

}  // namespace

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linearToSrgb(double l) {
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

RefTexture refTexture(const TexturePixels& pixels, Wrap wrap) {
  return {pixels.width, pixels.height, pixels.channels, {pixels.values.begin(), pixels.values.end()}, wrap};
}

glm::dvec4 sampleBilinear(const RefTexture& texture, const glm::dvec2& uv) {
  const double x = uv.x * texture.width - 0.5, y = uv.y * texture.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  const int x0 = texelIndex(int(fx), texture.width, texture.wrap),
            x1 = texelIndex(int(fx) + 1, texture.width, texture.wrap);
  const int y0 = texelIndex(int(fy), texture.height, texture.wrap),
            y1 = texelIndex(int(fy) + 1, texture.height, texture.wrap);
  auto texel = [&](int tx, int ty) {
    glm::dvec4 v(0.0, 0.0, 0.0, 1.0);
    for (uint32_t c = 0; c < texture.channels; ++c)
      v[int(c)] = texture.texels[(size_t(ty) * texture.width + size_t(tx)) * texture.channels + c];
    return v;
  };
  return (texel(x0, y0) * (1 - ax) + texel(x1, y0) * ax) * (1 - ay) +
         (texel(x0, y1) * (1 - ax) + texel(x1, y1) * ax) * ay;
}

glm::dvec3 acesFit(const glm::dvec3& color) {
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) {
    const double x = std::max(color[c], 0.0);
    out[c] = std::clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
  }
  return out;
}

std::vector<RefPixel> referenceFinal(const RefScene& scene) {
  const RenderMesh& mesh = *scene.mesh;
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(scene.model)));
  std::vector<RefPixel> pixels(size_t(scene.width) * scene.height);
  std::vector<Surface> surfaces(pixels.size());

  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    glm::dvec4 clip[3];
    glm::dvec2 window[3];
    bool behind = false;
    for (int k = 0; k < 3; ++k) {
      clip[k] = scene.viewProjection * (scene.model * glm::dvec4(glm::dvec3(mesh.positions[idx[k]]), 1.0));
      behind = behind || clip[k].w <= 0.0;
      // Window coordinates with the device's row order: the vertex stage's y sign, then the viewport.
      window[k] = {(clip[k].x / clip[k].w + 1.0) * 0.5 * scene.width,
                   (scene.clipYSign * clip[k].y / clip[k].w + 1.0) * 0.5 * scene.height};
    }
    if (behind) continue;
    // Facing from the unflipped NDC, where counter-clockwise is the front on every device.
    const double area = (window[1].x - window[0].x) * (window[2].y - window[0].y) -
                        (window[2].x - window[0].x) * (window[1].y - window[0].y);
    if (scene.clipYSign * area <= 0.0) continue;
    const double edgeLength[3] = {glm::length(window[2] - window[1]), glm::length(window[0] - window[2]),
                                  glm::length(window[1] - window[0])};
    const int xMin = std::max(0, int(std::floor(std::min({window[0].x, window[1].x, window[2].x}))));
    const int xMax =
        std::min(int(scene.width) - 1, int(std::ceil(std::max({window[0].x, window[1].x, window[2].x}))));
    const int yMin = std::max(0, int(std::floor(std::min({window[0].y, window[1].y, window[2].y}))));
    const int yMax =
        std::min(int(scene.height) - 1, int(std::ceil(std::max({window[0].y, window[1].y, window[2].y}))));
    for (int y = yMin; y <= yMax; ++y) {
      for (int x = xMin; x <= xMax; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        double b[3];
        b[1] = ((p.x - window[0].x) * (window[2].y - window[0].y) -
                (window[2].x - window[0].x) * (p.y - window[0].y)) /
               area;
        b[2] = ((window[1].x - window[0].x) * (p.y - window[0].y) -
                (p.x - window[0].x) * (window[1].y - window[0].y)) /
               area;
        b[0] = 1.0 - b[1] - b[2];
        if (b[0] < 0.0 || b[1] < 0.0 || b[2] < 0.0) continue;
        double depth = 0.0;
        for (int k = 0; k < 3; ++k) depth += b[k] * clip[k].z / clip[k].w;
        RefPixel& pixel = pixels[size_t(y) * scene.width + size_t(x)];
        if (pixel.covered && depth >= pixel.depth) continue;
        pixel.covered = true;
        pixel.depth = depth;
        // Distance to the edge opposite vertex k is b[k] times that vertex's height over it.
        pixel.edgeDistance = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k)
          pixel.edgeDistance = std::min(pixel.edgeDistance, b[k] * std::abs(area) / edgeLength[k]);
        // Perspective-correct weights: screen barycentrics over w, renormalised.
        double w[3], sum = 0.0;
        for (int k = 0; k < 3; ++k) sum += (w[k] = b[k] / clip[k].w);
        Surface& s = surfaces[size_t(y) * scene.width + size_t(x)];
        s = {};
        for (int k = 0; k < 3; ++k) {
          const double weight = w[k] / sum;
          const glm::vec4& tangent = mesh.tangents[idx[k]];
          s.position +=
              weight * glm::dvec3(scene.model * glm::dvec4(glm::dvec3(mesh.positions[idx[k]]), 1.0));
          s.normal += weight * (normalMatrix * glm::dvec3(mesh.normals[idx[k]]));
          s.uv += weight * glm::dvec2(mesh.uvs[idx[k]]);
          s.tangent += weight * glm::dvec4(glm::dmat3(scene.model) * glm::dvec3(tangent), double(tangent.w));
        }
      }
    }
  }
  for (size_t i = 0; i < pixels.size(); ++i)
    if (pixels[i].covered) pixels[i].color = shade(scene, surfaces[i]);
  return pixels;
}

}  // namespace dermis::test
