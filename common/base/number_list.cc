#include "common/base/number_list.h"

#include <charconv>
#include <cmath>
#include <string>

namespace remps {

std::optional<uint64_t> ParseUnsigned(std::string_view text) {
  uint64_t value = 0;
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return std::nullopt;
  return value;
}

std::optional<double> ParseNumber(std::string_view text) {
  // from_chars takes no leading '+'; people write one.
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return std::nullopt;
  return value;
}

std::optional<double> ParseFiniteNumber(std::string_view text) {
  const std::optional<double> value = ParseNumber(text);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

Result<std::vector<double>> ParseNumberList(std::string_view text,
                                            char separator) {
  std::vector<double> values;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(separator, begin), text.size());
    const std::string_view item = text.substr(begin, end - begin);
    const std::optional<double> value = ParseFiniteNumber(item);
    if (!value) {
      return InvalidArgumentError("'" + std::string(item) +
                                  "' is not a number");
    }
    values.push_back(*value);
    begin = end + 1;
  }
  return values;
}

Result<std::vector<double>> ParseUnitIntervalList(std::string_view what,
                                                  std::string_view text) {
  auto values = ParseNumberList(text);
  if (!values) {
    return InvalidArgumentError(std::string(what) + ": " +
                                values.error().message());
  }
  for (const double value : *values) {
    if (!(value >= 0 && value <= 1)) {
      return InvalidArgumentError(std::string(what) + ": " +
                                  std::to_string(value) + " is not in [0, 1]");
    }
  }
  return values;
}

}  // namespace remps
