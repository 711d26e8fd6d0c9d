// describe(FramePlan): the plan as text, for dermis-render --explain, logs and test failure messages.
#include <cstdio>
#include <string>

#include "dermis/frame_plan.h"

namespace dermis {
namespace {

std::string mebibytes(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f MiB", double(bytes) / (1024.0 * 1024.0));
  return text;
}

void appendResource(std::string& out, const PlannedResource& r) {
  out += "    " + r.name + ": ";
  if (r.isBuffer)
    out += "buffer";
  else
    out += std::to_string(r.width) + "x" + std::to_string(r.height) + " " + rhi::formatName(r.format);
  out += ", " + mebibytes(r.bytes) + "\n";
}

}  // namespace

std::string describe(const FramePlan& plan) {
  std::string out;
  for (const CharacterPlan& c : plan.characters) {
    out += "character '" + c.name + "' (id " + std::to_string(c.character) + ")";
    if (c.final.directLighting)
      out += ": lit directly in the final pass, no light texture";
    else
      out += ": light texture " + std::to_string(c.lightWidth) + "x" + std::to_string(c.lightHeight);
    if (c.screenDiameterPixels > 0.0f) {
      char diameter[48];
      std::snprintf(diameter, sizeof diameter, " (%.0f px on screen)", double(c.screenDiameterPixels));
      out += diameter;
    }
    if (c.reusesLightTexture) out += ", reused from the last frame";
    out += "\n  passes:\n";
    for (const PassPlan& pass : c.passes) {
      out += std::string("    ") + (pass.runs ? "+ " : "- ") + plannedPassName(pass.pass);
      out += pass.runs ? " [" + pass.variant + "]\n" : ": " + pass.omittedBecause + "\n";
      for (const std::string& why : pass.declined) out += "        not " + why + "\n";
    }
    if (!c.omittedFeatures.empty()) {
      out += "  compiled out:\n";
      for (const std::string& feature : c.omittedFeatures) out += "    " + feature + "\n";
    }
    out += "  resources:" + std::string(c.resources.empty() ? " none\n" : "\n");
    for (const PlannedResource& r : c.resources) appendResource(out, r);
  }
  out += "shared resources:" + std::string(plan.sharedResources.empty() ? " none (no shadow map)\n" : "\n");
  for (const PlannedResource& r : plan.sharedResources) appendResource(out, r);
  out += "shader variants used:\n";
  for (const std::string& variant : plan.shaderVariants) out += "    " + variant + "\n";
  out += "planned resource memory: " + mebibytes(plan.resourceBytes()) + "\n";
  return out;
}

}  // namespace dermis
