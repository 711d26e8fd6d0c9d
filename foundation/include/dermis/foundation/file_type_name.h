// What a path that is not a regular file is, for messages: every file reader refuses these, since reading one
// could block (a FIFO) or never end (/dev/zero), and "not found" or "malformed" would point the wrong way.
#pragma once

#include <filesystem>

namespace dermis {

inline const char* fileTypeName(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::fifo:
      return "a FIFO (named pipe)";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "a special file";
  }
}

}  // namespace dermis
