// Umbrella header of the render-hardware interface. Includes no GL or Vulkan header.
#pragma once

#include "dermis/rhi/command_list.h"
#include "dermis/rhi/descriptions.h"
#include "dermis/rhi/device.h"
#include "dermis/rhi/format.h"
#include "dermis/rhi/handles.h"
#include "dermis/rhi/log.h"
#include "dermis/rhi/message_id.h"
#include "dermis/rhi/owned.h"
#include "dermis/rhi/result.h"
