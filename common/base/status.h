// Errors as values. Every function that can fail because of its input (a file,
// the network, a user) returns Result<T> or Status instead of throwing or
// aborting; bugs are caught by REMPS_CHECK (check.h) instead.
//
// An Error carries a code, for callers that branch on the kind of failure, and
// a message that names what was wrong (the field, the value, the bound) for
// people who read it.

#ifndef REMPS_COMMON_BASE_STATUS_H_
#define REMPS_COMMON_BASE_STATUS_H_

#include <expected>
#include <string>
#include <string_view>
#include <utility>

namespace remps {

enum class ErrorCode {
  kInvalidArgument,     // input is malformed or outside its domain
  kOutOfRange,          // input is well-formed but outside the allowed bounds
  kNotFound,            // a named file, field or entity does not exist
  kFailedPrecondition,  // the call is not valid in the current state
  kNotIdentifiable,     // the question asked has no unique answer (see
                        // projections)
  kNumerical,    // a numerical procedure failed (non-finite, no convergence)
  kIo,           // reading or writing a file failed
  kUnavailable,  // a peer is not (yet) reachable
  kDeadlineExceeded,  // a bounded wait ran out
  kInternal,          // a failure inside a library we call
  kPermissionDenied,  // credentials missing, refused or not allowing this
};

std::string_view ErrorCodeName(ErrorCode code);

// `text` fit to be quoted in a message to a terminal: bytes that are not
// printable ASCII (control characters, escape sequences, damaged files) as
// \xNN, and cut after `max_chars` with "…". Input from files, the network or
// a user goes into messages through this.
std::string Printable(std::string_view text, size_t max_chars = 60);

class Error {
 public:
  Error(ErrorCode code, std::string message)
      : code_(code), message_(std::move(message)) {}

  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // "<code name>: <message>", for logs and command-line output.
  std::string ToString() const;

  // Returns a copy whose message is prefixed with `context: `, for callers that
  // add where the error happened (a file name, a field path).
  Error WithContext(std::string_view context) const;

 private:
  ErrorCode code_;
  std::string message_;
};

// std::expected with [[nodiscard]]: dropping an error on the floor is a
// compile error under -Werror (cast to void where a failure is advisory, and
// say why).
template <typename T>
class [[nodiscard]] Result : public std::expected<T, Error> {
 public:
  using std::expected<T, Error>::expected;
  Result(std::expected<T, Error> other)  // NOLINT: implicit by design
      : std::expected<T, Error>(std::move(other)) {}
};
using Status = Result<void>;

inline Status OkStatus() { return {}; }

inline std::unexpected<Error> MakeError(ErrorCode code, std::string message) {
  return std::unexpected<Error>(Error(code, std::move(message)));
}
inline std::unexpected<Error> InvalidArgumentError(std::string message) {
  return MakeError(ErrorCode::kInvalidArgument, std::move(message));
}
inline std::unexpected<Error> OutOfRangeError(std::string message) {
  return MakeError(ErrorCode::kOutOfRange, std::move(message));
}
inline std::unexpected<Error> NotFoundError(std::string message) {
  return MakeError(ErrorCode::kNotFound, std::move(message));
}
inline std::unexpected<Error> FailedPreconditionError(std::string message) {
  return MakeError(ErrorCode::kFailedPrecondition, std::move(message));
}
inline std::unexpected<Error> IoError(std::string message) {
  return MakeError(ErrorCode::kIo, std::move(message));
}

}  // namespace remps

// Evaluates `expr` (a Status or Result); returns its error from the enclosing
// function.
#define REMPS_RETURN_IF_ERROR(expr)                                  \
  do {                                                               \
    auto remps_status_ = (expr);                                     \
    if (!remps_status_) {                                            \
      return std::unexpected<::remps::Error>(remps_status_.error()); \
    }                                                                \
  } while (false)

#define REMPS_CONCAT_INNER_(a, b) a##b
#define REMPS_CONCAT_(a, b) REMPS_CONCAT_INNER_(a, b)

// `REMPS_ASSIGN_OR_RETURN(auto x, MakeX());` binds the value or returns the
// error.
#define REMPS_ASSIGN_OR_RETURN(lhs, expr)                                   \
  REMPS_ASSIGN_OR_RETURN_IMPL_(REMPS_CONCAT_(remps_result_, __LINE__), lhs, \
                               expr)
#define REMPS_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr)             \
  auto tmp = (expr);                                             \
  if (!tmp) return std::unexpected<::remps::Error>(tmp.error()); \
  lhs = std::move(*tmp)

#endif  // REMPS_COMMON_BASE_STATUS_H_
