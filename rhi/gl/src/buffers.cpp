// Buffers: immutable storage (glNamedBufferStorage) that stays writable through glNamedBufferSubData.
#include <string>

#include "dermis/rhi/common/description_checks.h"
#include "gl_device_impl.h"
#include "gl_util.h"

namespace dermis::rhi::gl {

Result<BufferHandle> GlDevice::createBuffer(const BufferDesc& desc, std::span<const std::byte> initialData) {
  DERMIS_TRY(checkLost());
  DERMIS_TRY(common::checkBufferDesc(desc, initialData));
  takeHostErrors("createBuffer");
  const std::string name = describe("buffer", desc.debugName);

  GlBuffer buffer{0, desc, {}};
  gl_.CreateBuffers(1, &buffer.name);
  // Dynamic storage keeps writeBuffer and the executor's sub-data updates legal; map-read asks the driver to
  // place readback buffers where the host reads them fast.
  GLbitfield flags = GL_DYNAMIC_STORAGE_BIT;
  if (hasFlag(desc.usage, BufferUsage::Readback)) flags |= GL_MAP_READ_BIT;
  gl_.NamedBufferStorage(buffer.name, GLsizeiptr(desc.size),
                         initialData.empty() ? nullptr : initialData.data(), flags);
  if (Status status = checkAllocation(gl_, "glNamedBufferStorage for " + name); !status) {
    gl_.DeleteBuffers(1, &buffer.name);
    return status.error();
  }
  labelObject(gl_, GL_BUFFER, buffer.name, desc.debugName);
  return buffers_.insert(std::move(buffer));
}

void GlDevice::destroy(BufferHandle handle) {
  if (handle.isNull() || lost_) return;
  GlBuffer buffer;
  if (!buffers_.erase(handle, &buffer)) return reportStale("buffer", buffers_.wasIssued(handle));
  gl_.DeleteBuffers(1, &buffer.name);
}

Status GlDevice::writeBuffer(BufferHandle handle, uint64_t offset, std::span<const std::byte> data) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(GlBuffer * buffer, findObject(*this, handle, "buffer", "writeBuffer"));
  DERMIS_TRY(common::checkBufferRange(buffer->desc, offset, data.size(), "writeBuffer"));
  if (!data.empty())
    gl_.NamedBufferSubData(buffer->name, GLintptr(offset), GLsizeiptr(data.size()), data.data());
  return okStatus();
}

Status GlDevice::readBuffer(BufferHandle handle, uint64_t offset, std::span<std::byte> out) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(GlBuffer * buffer, findObject(*this, handle, "buffer", "readBuffer"));
  if (!hasFlag(buffer->desc.usage, BufferUsage::Readback))
    return makeError(
        ErrorCode::InvalidUsage, MessageId::BufferNotReadable,
        "readBuffer " + describe("buffer", buffer->desc.debugName) + ": created without Readback usage");
  DERMIS_TRY(common::checkBufferRange(buffer->desc, offset, out.size(), "readBuffer"));
  // Makes shader writes visible to this read when the list recorded no transition to CopySrc after them.
  if (const GLbitfield bits =
          buffer->writes.transition(ResourceState::CopySrc, bufferBarrierBits(ResourceState::CopySrc)))
    gl_.MemoryBarrier(bits);
  if (!out.empty())
    gl_.GetNamedBufferSubData(buffer->name, GLintptr(offset), GLsizeiptr(out.size()), out.data());
  return okStatus();
}

}  // namespace dermis::rhi::gl
