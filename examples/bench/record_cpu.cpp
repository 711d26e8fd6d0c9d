#include "record_cpu.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/renderer.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/owned.h"
#include "headless_device.h"

namespace dermis::bench {
namespace {

constexpr uint32_t kWarmUpFrames = 3;  // pipelines, allocations, a static scene's first full frame

// CPU time of the calling thread only: the record call, not the driver threads llvmpipe and lavapipe run.
double threadCpuMicroseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e6 + double(t.tv_nsec) * 1e-3;
}

glm::mat4 pose(uint32_t frame, uint32_t character) {
  const float angle = 0.05f * std::sin(0.3f * float(frame) + float(character));
  return glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f));
}

// Heads bound to one joint, on a 4-wide grid in front of the camera.
Result<std::vector<CharacterId>> addHeads(Renderer& renderer, uint32_t count, uint32_t lightSize) {
  const ControlMesh cage = makeDefaultHeadCage();
  const Material material = makeDefaultHeadMaterial();
  std::vector<CharacterId> ids;
  for (uint32_t i = 0; i < count; ++i) {
    CharacterDesc desc;
    desc.name = "head" + std::to_string(i);
    desc.cage = cage;
    desc.cage.joints.assign(cage.positions.size(), glm::uvec4(0));
    desc.cage.weights.assign(cage.positions.size(), glm::vec4(1, 0, 0, 0));
    desc.jointCount = 1;
    desc.material = material;
    desc.lightTextureWidth = desc.lightTextureHeight = lightSize;
    const glm::vec3 offset(0.3f * (float(i % 4) - 1.5f), 0.3f * (float(i / 4) - 1.5f), 0.0f);
    desc.modelToWorld = glm::translate(glm::mat4(1.0f), offset);
    DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer.addCharacter(desc));
    const glm::mat4 rest = pose(0, i);
    DERMIS_TRY(renderer.setJointMatrices(id, std::span(&rest, 1)));
    ids.push_back(id);
  }
  return ids;
}

struct Case {
  uint32_t characters;
  bool animated;
};

struct Measured {
  double recordPerCharacter = 0.0;  // µs of recordFrame per character
  double submit = 0.0;              // µs of device.submit for the whole frame
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Medians over `frames` timed frames of the recording thread's CPU time.
Result<Measured> measure(rhi::Device& device, const FrameTarget& target, const Case& c, uint32_t frames,
                         uint32_t lightSize) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
  DERMIS_ASSIGN_OR_RETURN(std::vector<CharacterId> ids, addHeads(*renderer, c.characters, lightSize));
  Camera camera;
  camera.position = {0.0f, 0.0f, 2.4f};
  camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(40.0f), 1.0f, 0.05f, 10.0f);
  const std::vector<Light> lights = makeDefaultLights();
  const RenderSettings settings;
  auto* mock = dynamic_cast<rhi::mock::MockDevice*>(&device);
  std::vector<double> perCharacter, submits;
  for (uint32_t f = 0; f < kWarmUpFrames + frames; ++f) {
    if (c.animated)
      for (uint32_t i = 0; i < ids.size(); ++i) {
        const glm::mat4 m = pose(f + 1, i);
        DERMIS_TRY(renderer->setJointMatrices(ids[i], std::span(&m, 1)));
      }
    DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
    const double start = threadCpuMicroseconds();
    DERMIS_TRY(renderer->recordFrame(*list, camera, lights, settings, target));
    const double spent = threadCpuMicroseconds() - start;
    DERMIS_TRY(device.submit(*list));
    const double submitted = threadCpuMicroseconds() - start - spent;
    DERMIS_TRY(device.waitIdle());
    if (mock) mock->clearCalls();  // the mock keeps every call it saw: keep a long run's memory flat
    if (f < kWarmUpFrames) continue;
    perCharacter.push_back(spent / double(c.characters));
    submits.push_back(submitted);
  }
  return Measured{median(perCharacter), median(submits)};
}

Status measureDevice(rhi::Device& device, uint32_t frames, uint32_t lightSize, uint32_t image) {
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({image, image, 1, rhi::Format::RGBA16F,
                                             rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled,
                                             "bench.color"})));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      rhi::own(device, device.createTexture({image, image, 1, rhi::Format::D32F,
                                             rhi::TextureUsage::DepthTarget, "bench.depth"})));
  const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), image, image, true, glm::vec4(0)};
  const rhi::DeviceInfo& info = device.info();
  const std::string label = std::string(rhi::backendName(info.backend)) + " (" + info.name + ")";
  Measured row[4] = {};
  const Case cases[] = {{1, false}, {16, false}, {1, true}, {16, true}};
  for (int i = 0; i < 4; ++i) {
    DERMIS_ASSIGN_OR_RETURN(row[i], measure(device, target, cases[i], frames, lightSize));
  }
  std::printf("%-44.44s %9.1f %9.1f %9.1f %9.1f %7.2f %7.2f %9.1f\n", label.c_str(),
              row[0].recordPerCharacter, row[1].recordPerCharacter, row[2].recordPerCharacter,
              row[3].recordPerCharacter, row[1].recordPerCharacter / row[0].recordPerCharacter,
              row[3].recordPerCharacter / row[2].recordPerCharacter, row[3].submit);
  std::fflush(stdout);
  return okStatus();
}

}  // namespace

Status runRecordCpu(uint32_t frames, uint32_t lightSize, uint32_t image) {
  std::printf("%-44s %9s %9s %9s %9s %7s %7s %9s\n", "backend (device)", "static 1", "static 16", "anim 1",
              "anim 16", "16/1 st", "16/1 an", "submit");
  rhi::mock::MockDeviceDesc mockDesc;
  mockDesc.info.name = "mock";
  const std::unique_ptr<rhi::mock::MockDevice> mock = rhi::mock::createMockDevice(mockDesc);
  DERMIS_TRY(measureDevice(*mock, frames, lightSize, image));
  for (cli::Backend backend : {cli::Backend::Gl, cli::Backend::Vulkan}) {
    Result<cli::HeadlessDevice> headless = cli::createHeadlessDevice(backend);
    if (!headless.ok()) {
      std::printf("%-44s unavailable: %s\n", backend == cli::Backend::Gl ? "OpenGL" : "Vulkan",
                  headless.error().describe().c_str());
      continue;
    }
    DERMIS_TRY(measureDevice(headless->device(), frames, lightSize, image));
  }
  std::printf(
      "(microseconds of the recording thread's CPU time per character inside Renderer::recordFrame, median "
      "of "
      "%u frames after %u warm-up frames; submit and the GPU excluded; %u^2 light textures, %u^2 target; "
      "16/1: per-character ratio, 1 = linear; submit: CPU time of device.submit for the animated 16-head "
      "frame, not per character)\n",
      frames, kWarmUpFrames, lightSize, image);
  return okStatus();
}

}  // namespace dermis::bench
