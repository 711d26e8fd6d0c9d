#include "dermis/rhi/validation/validating_device.h"

#include <string>

#include "dermis/rhi/validation/error_codes.h"
#include "dermis/rhi/validation/validating_command_list.h"

namespace dermis::rhi {

ValidatingDevice::ValidatingDevice(std::unique_ptr<Device> inner, std::unique_ptr<DeviceFacts> facts)
    : inner_(std::move(inner)), facts_(std::move(facts)) {}

Result<std::unique_ptr<CommandList>> ValidatingDevice::createCommandList() {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<CommandList> list, inner_->createCommandList());
  return std::unique_ptr<CommandList>(std::make_unique<ValidatingCommandList>(*facts_, std::move(list)));
}

Result<CommandList*> ValidatingDevice::sealForBackend(CommandList& list, const char* call) {
  auto* validating = dynamic_cast<ValidatingCommandList*>(&list);
  if (!validating || &validating->facts() != facts_.get())
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument,
                     std::string(call) + ": the command list was created by another device");
  DERMIS_TRY(validating->seal());
  return &validating->inner();
}

Status ValidatingDevice::submit(CommandList& list) {
  DERMIS_ASSIGN_OR_RETURN(CommandList * inner, sealForBackend(list, "submit"));
  return inner_->submit(*inner);
}

Device& unwrapDevice(Device& device) {
  auto* validating = dynamic_cast<ValidatingDevice*>(&device);
  return validating ? validating->inner() : device;
}

const Device& unwrapDevice(const Device& device) {
  const auto* validating = dynamic_cast<const ValidatingDevice*>(&device);
  return validating ? validating->inner() : device;
}

std::unique_ptr<Device> validated(std::unique_ptr<Device> inner, std::unique_ptr<DeviceFacts> facts,
                                  bool validate) {
  if (!validate) return inner;
  return std::make_unique<ValidatingDevice>(std::move(inner), std::move(facts));
}

}  // namespace dermis::rhi
