#include "file_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "dermis/foundation/file_type_name.h"
#include "errors.h"

namespace dermis::import::detail {
namespace {

Error fileError(std::string_view what, const std::filesystem::path& path, const std::string& problem) {
  return importError(MessageId::GltfFile, std::string(what) + " '" + path.string() + "' " + problem,
                     ErrorCode::Io);
}

// Closes the descriptor on every path out of readRegularFile.
struct FileDescriptor {
  int fd = -1;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string nonRegularFileKind(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return {};
  return fileTypeName(status.type());
}

Result<std::vector<std::byte>> readRegularFile(const std::filesystem::path& path, uint64_t maxBytes,
                                               std::string_view what) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return fileError(what, path, "not found");
  if (!std::filesystem::is_regular_file(status))
    return fileError(what, path, std::string("is ") + fileTypeName(status.type()) + ", not a regular file");
  // Non-blocking, so that a FIFO put in the file's place after the check cannot block the open; fstat then
  // looks at what was actually opened.
  FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  struct stat info {};
  if (file.fd < 0 || ::fstat(file.fd, &info) != 0)
    return fileError(what, path, std::string("cannot be opened: ") + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) return fileError(what, path, "is not a regular file");
  const uint64_t size = uint64_t(info.st_size);
  if (size > maxBytes)
    return fileError(
        what, path,
        "has " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(maxBytes));
  std::vector<std::byte> bytes(size);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t got = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return fileError(what, path, std::string("cannot be read: ") + std::strerror(errno));
    if (got == 0) return fileError(what, path, "became shorter while it was read");
    done += size_t(got);
  }
  return bytes;
}

}  // namespace dermis::import::detail
