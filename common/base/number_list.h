// Parsing numbers from text — command lines, run-directory files — with
// std::from_chars: the whole text must be the number, nothing is thrown.

#ifndef REMPS_COMMON_BASE_NUMBER_LIST_H_
#define REMPS_COMMON_BASE_NUMBER_LIST_H_

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "common/base/status.h"

namespace remps {

// A whole unsigned decimal integer, or nothing.
std::optional<uint64_t> ParseUnsigned(std::string_view text);
// A whole number, "nan" and "inf" included (what a CSV file of results may
// hold), or nothing.
std::optional<double> ParseNumber(std::string_view text);
// A whole finite number ("1", "-0.5", "2e3"), or nothing.
std::optional<double> ParseFiniteNumber(std::string_view text);

// A list of numbers ("0.5,1,2"); errors quote the offending item. Fails on an
// empty list, an empty item or an item that is not a finite
// number.
Result<std::vector<double>> ParseNumberList(std::string_view text,
                                            char separator = ',');

// ParseNumberList() of numbers in [0, 1] (setups, configurations); errors
// start with `what` (a flag's name) and name the value outside.
Result<std::vector<double>> ParseUnitIntervalList(std::string_view what,
                                                  std::string_view text);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_NUMBER_LIST_H_
