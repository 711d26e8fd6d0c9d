#include "stability_device.h"
#include "checked_gl_device.h"

#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/gl/gl_device.h"

namespace dermis::stability {
namespace {

class GlStabilityDevice final : public StabilityDevice {
 public:
  explicit GlStabilityDevice(egl::HeadlessGl gl) : gl_(std::move(gl)) {}
  rhi::Device& device() override { return *gl_.device; }
  uint32_t driverErrorCount() const override { return rhi::gl::debugErrorCount(*gl_.device); }

 private:
  egl::HeadlessGl gl_;
};

}  // namespace

const std::vector<std::string>& stabilityBackends() {
  static const std::vector<std::string> backends{"gl"};
  return backends;
}

Result<std::unique_ptr<StabilityDevice>> createStabilityDevice(const std::string& backend) {
  if (backend == "gl") {
    DERMIS_ASSIGN_OR_RETURN(egl::HeadlessGl gl, test::createCheckedGlDevice());
    return std::unique_ptr<StabilityDevice>(new GlStabilityDevice(std::move(gl)));
  }
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings,
                   "stability suite: no device factory for backend '" + backend + "'");
}

}  // namespace dermis::stability
