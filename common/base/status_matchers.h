// GoogleTest matchers for errors as values, so that a bad-input test says which
// error it expects, not only that one came back:
//
//   EXPECT_THAT(Parse("x"), HasError(ErrorCode::kInvalidArgument));
//   EXPECT_THAT(Load(path), HasError(ErrorCode::kNotFound, "missing.txt"));
//
// The second form also requires the message to contain the text (the field,
// file or value the error must name). Test-only.

#ifndef REMPS_COMMON_BASE_STATUS_MATCHERS_H_
#define REMPS_COMMON_BASE_STATUS_MATCHERS_H_

#include <gmock/gmock.h>

#include <string>

#include "common/base/status.h"

namespace remps {

MATCHER_P(HasError, code,
          std::string(negation ? "is not" : "is") + " an error with code " +
              std::string(ErrorCodeName(code))) {
  if constexpr (!requires { arg.error().code(); }) {
    *result_listener << "NOT-A-RESULT";
    return false;
  } else {
    if (arg.has_value()) {
      *result_listener << "which succeeded";
      return false;
    }
    *result_listener << "whose error is " << arg.error().ToString();
    return arg.error().code() == code;
  }
}

MATCHER_P2(HasError, code, text,
           std::string(negation ? "is not" : "is") + " an error with code " +
               std::string(ErrorCodeName(code)) + " naming '" +
               std::string(text) + "'") {
  if (arg.has_value()) {
    *result_listener << "which succeeded";
    return false;
  }
  *result_listener << "whose error is " << arg.error().ToString();
  return arg.error().code() == code &&
         arg.error().message().find(text) != std::string::npos;
}

}  // namespace remps

#endif  // REMPS_COMMON_BASE_STATUS_MATCHERS_H_
