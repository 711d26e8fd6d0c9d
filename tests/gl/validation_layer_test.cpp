// The validation layer over the GL backend: gl::createDevice wraps the backend's device by default, backend
// functions see through the wrapper, and validateUsage = false gives the bare device that still renders.
#include <gtest/gtest.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "checked_gl_device.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/gl/gl_device.h"
#include "dermis/rhi/rhi.h"
#include "dermis/rhi/validation/validating_device.h"
#include "gl_test_support.h"

namespace dermis::rhi {
namespace {

using test::failsWith;

std::unique_ptr<Device> glDevice(bool validateUsage) {
  gl::GlDeviceDesc desc;
  desc.getProcAddress = &egl::HeadlessContext::getProcAddress;
  desc.log = test::checkedGlLog();
  desc.validateUsage = validateUsage;
  auto device = gl::createDevice(desc);
  EXPECT_TRUE(device.ok()) << device.error().describe();
  return device.ok() ? std::move(device).value() : nullptr;
}

TEST(GlValidationLayer, TheFactoryWrapsTheBackendDeviceAndBackendFunctionsSeeThroughIt) {
  auto context = egl::HeadlessContext::create({});
  ASSERT_TRUE(context.ok()) << context.error().describe();
  std::unique_ptr<Device> device = glDevice(true);
  ASSERT_NE(device, nullptr);
  ASSERT_NE(dynamic_cast<ValidatingDevice*>(device.get()), nullptr);
  Device& inner = unwrapDevice(*device);
  EXPECT_NE(&inner, device.get());
  EXPECT_EQ(dynamic_cast<ValidatingDevice*>(&inner), nullptr);

  auto texture = device->createTexture({4, 4, 1, Format::RGBA8, TextureUsage::Sampled, "layer.texture"});
  ASSERT_TRUE(texture.ok()) << texture.error().describe();
  EXPECT_NE(gl::nativeTexture(*device, texture.value()), 0u);
  EXPECT_EQ(gl::nativeTexture(*device, texture.value()), gl::nativeTexture(inner, texture.value()));

  auto list = device->createCommandList();
  ASSERT_TRUE(list.ok()) << list.error().describe();
  list.value()->draw(3);
  EXPECT_TRUE(failsWith(list.value()->status(), MessageId::CmdDrawWithoutPipeline));
  EXPECT_TRUE(failsWith(device->submit(*list.value()), MessageId::CmdDrawWithoutPipeline));
  device->destroy(texture.value());
}

TEST(GlValidationLayer, WithoutValidationTheBareBackendDeviceCopies) {
  auto context = egl::HeadlessContext::create({});
  ASSERT_TRUE(context.ok()) << context.error().describe();
  std::unique_ptr<Device> device = glDevice(false);
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(dynamic_cast<ValidatingDevice*>(device.get()), nullptr);
  EXPECT_EQ(&unwrapDevice(*device), device.get());

  std::vector<std::byte> source(64);
  for (size_t i = 0; i < source.size(); ++i) source[i] = std::byte(i + 1);
  auto src = device->createBuffer({64, BufferUsage::CopySrc, "bare.src"}, source);
  auto dst =
      device->createBuffer({64, BufferUsage::CopyDst | BufferUsage::Readback, "bare.dst"}, test::poison(64));
  ASSERT_TRUE(src.ok() && dst.ok());
  auto list = device->createCommandList();
  ASSERT_TRUE(list.ok()) << list.error().describe();
  list.value()->copyBuffer(src.value(), 0, dst.value(), 0, 64);
  ASSERT_TRUE(device->submit(*list.value()).ok());
  std::vector<std::byte> read = test::poison(64);
  ASSERT_TRUE(device->readBuffer(dst.value(), 0, read).ok());
  EXPECT_EQ(read, source);
  device->destroy(src.value());
  device->destroy(dst.value());
}

// The layer asks the backend for what an object is, so a texture the host imported is checked by the
// description it was imported with.
TEST(GlValidationLayer, ImportedTexturesAreValidatedByTheirImportedDescription) {
  auto context = egl::HeadlessContext::create({});
  ASSERT_TRUE(context.ok()) << context.error().describe();
  std::unique_ptr<Device> host = glDevice(false);  // owns the GL texture the other device imports
  std::unique_ptr<Device> device = glDevice(true);
  ASSERT_TRUE(host && device);
  const TextureDesc desc{
      4, 4, 1, Format::RGBA8, TextureUsage::Sampled | TextureUsage::CopySrc, "host.texture"};
  auto hostTexture = host->createTexture(desc);
  ASSERT_TRUE(hostTexture.ok()) << hostTexture.error().describe();
  TextureDesc imported = desc;
  imported.usage = TextureUsage::CopySrc;  // declared without Sampled usage
  auto texture = gl::importTexture(*device, gl::nativeTexture(*host, hostTexture.value()), imported);
  ASSERT_TRUE(texture.ok()) << texture.error().describe();
  auto sampler = device->createSampler({});
  ASSERT_TRUE(sampler.ok()) << sampler.error().describe();

  auto list = device->createCommandList();
  ASSERT_TRUE(list.ok()) << list.error().describe();
  list.value()->bindTexture(0, texture.value(), sampler.value());
  EXPECT_TRUE(
      failsWith(list.value()->status(), MessageId::CmdWrongUsage, {"'host.texture'", "lacks Sampled"}));
  device->destroy(texture.value());
  device->destroy(sampler.value());
  host->destroy(hostTexture.value());
}

}  // namespace
}  // namespace dermis::rhi
