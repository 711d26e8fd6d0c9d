// Errors cross every Dermis API as values: a Result<T> holds either a T or an Error, a Status nothing or an
// Error. Shared by every library (rhi, the plugin, import, image, the integrations), each with its own
// message ids (dermis/foundation/message_id.h).
#pragma once

#include <cassert>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>

#include "dermis/foundation/message_id.h"

namespace dermis {

// Broad classes of failure, for callers that branch on the kind of problem.
enum class ErrorCode : uint32_t {
  InvalidArgument,    // a description or parameter is out of range or inconsistent
  UnsupportedFormat,  // a format the device or the call cannot handle
  Unsupported,        // a feature the device lacks (e.g. GL below 4.5)
  InvalidHandle,      // a null, destroyed or foreign handle
  InvalidUsage,       // a call out of order or against a resource's declared usage
  ShaderCompile,      // GLSL/SPIR-V did not compile or link
  OutOfMemory,        // the device could not allocate
  DeviceLost,         // the context or device was lost
  Backend,            // any other error the backend reported
  Io,                 // file or data could not be read
  InvalidData,        // input data is malformed
};

const char* errorCodeName(ErrorCode code);

// `id` is a stable message number of the library that raised it; `idName` its dotted name, a static string.
struct Error {
  ErrorCode code = ErrorCode::Backend;
  uint32_t id = 0;
  const char* idName = "none";
  std::string message;

  // "[1200 rhi.texture.zero_size] createTexture 'light': width and height must be > 0"
  std::string describe() const;
};

// An Error with any library's message id (rhi::MessageId, dermis::MessageId, import::MessageId, ...).
template <MessageIdEnum Id>
Error makeError(ErrorCode code, Id id, std::string message) {
  return Error{code, uint32_t(id), messageIdName(id), std::move(message)};
}

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    assert(!ok_);
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

using Status = Result<void>;

inline Status okStatus() {
  return {};
}

}  // namespace dermis

// Propagate an error from an expression returning Result<...>/Status.
#define DERMIS_TRY(expr)                                             \
  do {                                                               \
    auto dermis_try_result_ = (expr);                                \
    if (!dermis_try_result_.ok()) return dermis_try_result_.error(); \
  } while (0)

#define DERMIS_CONCAT_INNER_(a, b) a##b
#define DERMIS_CONCAT_(a, b) DERMIS_CONCAT_INNER_(a, b)
// Bind the value of a Result<T> expression to `lhs`, or return its error.
#define DERMIS_ASSIGN_OR_RETURN(lhs, expr) \
  DERMIS_ASSIGN_OR_RETURN_IMPL_(DERMIS_CONCAT_(dermis_r_, __LINE__), lhs, expr)
#define DERMIS_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                  \
  if (!tmp.ok()) return tmp.error();                  \
  lhs = std::move(tmp).value()
