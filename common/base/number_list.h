// Parsing lists of numbers given on command lines ("0.5,1,2"): every item must
// be a whole finite number; errors quote the offending item.

#ifndef REMPS_COMMON_BASE_NUMBER_LIST_H_
#define REMPS_COMMON_BASE_NUMBER_LIST_H_

#include <string_view>
#include <vector>

#include "common/base/status.h"

namespace remps {

// Fails on an empty list, an empty item or an item that is not a finite
// number.
Result<std::vector<double>> ParseNumberList(std::string_view text,
                                            char separator = ',');

}  // namespace remps

#endif  // REMPS_COMMON_BASE_NUMBER_LIST_H_
