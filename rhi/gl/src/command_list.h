// The GL backend's command list: the shared recorder (rhi/common) over the GL device's objects. Recording
// touches no GL; the executor (execute.cpp) translates the recorded commands.
#pragma once

#include "dermis/rhi/common/command_recorder.h"

namespace dermis::rhi::gl {

class GlDevice;

using GlCommandList = common::DeviceCommandList<GlDevice>;
using common::RecordedList;
namespace cmd = common::cmd;

}  // namespace dermis::rhi::gl
