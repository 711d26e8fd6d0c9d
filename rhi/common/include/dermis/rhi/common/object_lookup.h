// Finding a device's live objects by handle, for the checks every backend makes before using one.
#pragma once

#include <string>
#include <string_view>

#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/result.h"
#include "dermis/rhi/validation/device_facts.h"
#include "dermis/rhi/validation/error_codes.h"

namespace dermis::rhi::common {

using rhi::describe;

// The live object behind a handle (DeviceT::object returns null for null or stale handles), or
// HandleNull/HandleStale naming the call and the kind of object.
template <class DeviceT, class HandleT>
auto findObject(DeviceT& device, HandleT handle, const char* kind, std::string_view call)
    -> Result<decltype(device.object(handle))> {
  if (auto* object = device.object(handle)) return object;
  return validationError(
      handle.isNull() ? MessageId::HandleNull : MessageId::HandleStale,
      std::string(call) + ": " + (handle.isNull() ? "null " : "stale ") + kind + " handle");
}

// The shader for one stage slot of a pipeline description ("vertexShader"), or an error when it is not live
// or of another stage.
template <class DeviceT>
auto stageShader(DeviceT& device, ShaderHandle handle, ShaderStage stage, const char* slot,
                 const std::string& name) -> Result<decltype(device.object(handle))> {
  DERMIS_ASSIGN_OR_RETURN(auto* shader, findObject(device, handle, "shader", name + " " + slot));
  if (shader->stage != stage)
    return validationError(MessageId::ShaderWrongStage,
                           name + ": " + slot + " is " + shaderStageName(shader->stage) + " shader " +
                               shader->debugName + ", expected a " + shaderStageName(stage) + " shader");
  return shader;
}

}  // namespace dermis::rhi::common
