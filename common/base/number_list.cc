#include "common/base/number_list.h"

#include <cmath>
#include <string>

namespace remps {

Result<std::vector<double>> ParseNumberList(std::string_view text,
                                            char separator) {
  std::vector<double> values;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(separator, begin), text.size());
    const std::string item(text.substr(begin, end - begin));
    size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(value)) {
      return InvalidArgumentError("'" + item + "' is not a number");
    }
    values.push_back(value);
    begin = end + 1;
  }
  return values;
}

}  // namespace remps
