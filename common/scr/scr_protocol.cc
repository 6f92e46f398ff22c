#include "common/scr/scr_protocol.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

namespace remps {
namespace {

struct Group {
  std::string_view name;
  std::vector<std::string_view> values;
};

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0';
}

// Splits "(name v …)(name v …)…" into groups; no nesting, nothing between
// groups but white space (and the NUL bytes C clients send).
Result<std::vector<Group>> ParseGroups(std::string_view text) {
  if (text.size() > kScrMaxMessageBytes) {
    return InvalidArgumentError(
        "SCR message of " + std::to_string(text.size()) +
        " bytes; the limit is " + std::to_string(kScrMaxMessageBytes));
  }
  std::vector<Group> groups;
  size_t i = 0;
  while (true) {
    while (i < text.size() && IsSpace(text[i])) ++i;
    if (i == text.size()) break;
    if (text[i] != '(') {
      return InvalidArgumentError("SCR message: expected '(' at byte " +
                                  std::to_string(i));
    }
    const size_t close = text.find(')', i + 1);
    if (close == std::string_view::npos) {
      return InvalidArgumentError("SCR message: unclosed group at byte " +
                                  std::to_string(i));
    }
    const std::string_view body = text.substr(i + 1, close - i - 1);
    if (body.find('(') != std::string_view::npos) {
      return InvalidArgumentError("SCR message: nested '(' at byte " +
                                  std::to_string(i));
    }
    Group group;
    size_t j = 0;
    while (j < body.size()) {
      while (j < body.size() && IsSpace(body[j])) ++j;
      size_t end = j;
      while (end < body.size() && !IsSpace(body[end])) ++end;
      if (end > j) {
        if (group.name.empty())
          group.name = body.substr(j, end - j);
        else
          group.values.push_back(body.substr(j, end - j));
      }
      j = end;
    }
    if (group.name.empty()) {
      return InvalidArgumentError("SCR message: empty group at byte " +
                                  std::to_string(i));
    }
    for (const Group& seen : groups) {
      if (seen.name == group.name) {
        return InvalidArgumentError("SCR message: group '" +
                                    std::string(group.name) +
                                    "' appears twice");
      }
    }
    groups.push_back(std::move(group));
    i = close + 1;
  }
  return groups;
}

const Group* Find(const std::vector<Group>& groups, std::string_view name) {
  for (const Group& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

Result<double> ToDouble(std::string_view name, std::string_view text) {
  double value = 0;
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    return InvalidArgumentError("SCR group '" + std::string(name) + "': '" +
                                std::string(text) + "' is not a finite number");
  }
  return value;
}

// The values of group `name`, which must hold exactly `count` numbers.
Result<std::vector<double>> Numbers(const std::vector<Group>& groups,
                                    std::string_view name, size_t count) {
  const Group* group = Find(groups, name);
  if (group == nullptr) {
    return InvalidArgumentError("SCR message: no group '" + std::string(name) +
                                "'");
  }
  if (group->values.size() != count) {
    return InvalidArgumentError("SCR group '" + std::string(name) + "' has " +
                                std::to_string(group->values.size()) +
                                " values; expected " + std::to_string(count));
  }
  std::vector<double> values;
  for (std::string_view v : group->values) {
    REMPS_ASSIGN_OR_RETURN(const double value, ToDouble(name, v));
    values.push_back(value);
  }
  return values;
}

Result<double> Number(const std::vector<Group>& groups, std::string_view name) {
  REMPS_ASSIGN_OR_RETURN(const std::vector<double> v, Numbers(groups, name, 1));
  return v[0];
}

// An optional one-number group: `fallback` when absent.
Result<double> NumberOr(const std::vector<Group>& groups, std::string_view name,
                        double fallback) {
  if (Find(groups, name) == nullptr) return fallback;
  return Number(groups, name);
}

Result<int> IntegerOr(const std::vector<Group>& groups, std::string_view name,
                      int fallback) {
  REMPS_ASSIGN_OR_RETURN(const double value, NumberOr(groups, name, fallback));
  if (value != std::round(value) || std::abs(value) > 1000) {
    return InvalidArgumentError("SCR group '" + std::string(name) +
                                "': expected a small integer");
  }
  return static_cast<int>(value);
}

void AppendNumber(std::string& out, double value) {
  char buffer[32];
  // The shortest text that reads back as the same double.
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, error == std::errc() ? end : buffer);
}

void AppendGroup(std::string& out, std::string_view name,
                 std::span<const double> values) {
  out += '(';
  out += name;
  for (double v : values) {
    out += ' ';
    AppendNumber(out, v);
  }
  out += ')';
}

void AppendGroup(std::string& out, std::string_view name, double value) {
  AppendGroup(out, name, std::span<const double>(&value, 1));
}

}  // namespace

bool LooksLikeIdentification(std::string_view message) {
  const size_t open = message.find('(');
  return open != std::string_view::npos && open > 0 &&
         message.substr(open).starts_with("(init");
}

std::string FormatIdentification(const ScrIdentification& id) {
  std::string out = id.client_id;
  AppendGroup(out, "init", id.range_angles);
  if (id.setup) AppendGroup(out, "setup", *id.setup);
  if (id.seed) out += "(seed " + std::to_string(*id.seed) + ")";
  return out;
}

Result<ScrIdentification> ParseIdentification(std::string_view message) {
  const size_t open = message.find('(');
  if (open == std::string_view::npos || open == 0) {
    return InvalidArgumentError(
        "SCR identification: expected a client id, then '(init'");
  }
  ScrIdentification id;
  id.client_id = std::string(message.substr(0, open));
  if (!std::all_of(id.client_id.begin(), id.client_id.end(),
                   [](unsigned char c) { return std::isalnum(c); })) {
    return InvalidArgumentError("SCR identification: client id '" +
                                id.client_id + "' is not alphanumeric");
  }
  REMPS_ASSIGN_OR_RETURN(const std::vector<Group> groups,
                         ParseGroups(message.substr(open)));
  REMPS_ASSIGN_OR_RETURN(const std::vector<double> angles,
                         Numbers(groups, "init", kRangeFinders));
  std::copy(angles.begin(), angles.end(), id.range_angles.begin());
  if (Find(groups, "setup") != nullptr) {
    REMPS_ASSIGN_OR_RETURN(const std::vector<double> setup,
                           Numbers(groups, "setup", kRacingSetupDim));
    for (size_t k = 0; k < setup.size(); ++k) {
      if (setup[k] < 0 || setup[k] > 1) {
        return OutOfRangeError(
            "SCR identification: setup value " + std::to_string(k) + " is " +
            std::to_string(setup[k]) + "; setups are normalised to [0, 1]");
      }
    }
    id.setup.emplace();
    std::copy(setup.begin(), setup.end(), id.setup->begin());
  }
  if (const Group* seed = Find(groups, "seed")) {
    uint64_t value = 0;
    const std::string_view text =
        seed->values.size() == 1 ? seed->values[0] : std::string_view();
    const auto [end, error] =
        std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() ||
        end != text.data() + text.size()) {
      return InvalidArgumentError(
          "SCR identification: seed must be one unsigned 64-bit integer");
    }
    id.seed = value;
  }
  return id;
}

std::string FormatSensors(const ScrSensors& s) {
  const std::span<const double> o(s.observation);
  std::string out;
  out.reserve(1024);
  AppendGroup(out, "angle", o[0]);
  AppendGroup(out, "curLapTime", s.current_lap_time);
  AppendGroup(out, "damage", 0.0);
  AppendGroup(out, "distFromStart", s.distance_from_start);
  AppendGroup(out, "distRaced", s.distance_raced);
  AppendGroup(out, "gear", s.gear);
  AppendGroup(out, "racePos", 1.0);
  AppendGroup(out, "rpm", o[1]);
  AppendGroup(out, "speedX", o[2]);
  AppendGroup(out, "speedY", o[3]);
  AppendGroup(out, "speedZ", o[4]);
  AppendGroup(out, "track", o.subspan(kTrackIndex, kRangeFinders));
  AppendGroup(out, "trackPos", o[kTrackPosIndex]);
  AppendGroup(out, "wheelSpinVel", o.subspan(kTrackPosIndex + 1, 4));
  AppendGroup(out, "z", 0.0);
  return out;
}

Result<ScrSensors> ParseSensors(std::string_view message) {
  REMPS_ASSIGN_OR_RETURN(const std::vector<Group> groups, ParseGroups(message));
  ScrSensors s;
  double* o = s.observation.data();
  REMPS_ASSIGN_OR_RETURN(o[0], Number(groups, "angle"));
  REMPS_ASSIGN_OR_RETURN(o[1], Number(groups, "rpm"));
  REMPS_ASSIGN_OR_RETURN(o[2], Number(groups, "speedX"));
  REMPS_ASSIGN_OR_RETURN(o[3], Number(groups, "speedY"));
  REMPS_ASSIGN_OR_RETURN(o[4], Number(groups, "speedZ"));
  REMPS_ASSIGN_OR_RETURN(const std::vector<double> track,
                         Numbers(groups, "track", kRangeFinders));
  std::copy(track.begin(), track.end(), o + kTrackIndex);
  REMPS_ASSIGN_OR_RETURN(o[kTrackPosIndex], Number(groups, "trackPos"));
  REMPS_ASSIGN_OR_RETURN(const std::vector<double> spin,
                         Numbers(groups, "wheelSpinVel", 4));
  std::copy(spin.begin(), spin.end(), o + kTrackPosIndex + 1);
  REMPS_ASSIGN_OR_RETURN(s.gear, IntegerOr(groups, "gear", 0));
  REMPS_ASSIGN_OR_RETURN(s.current_lap_time, NumberOr(groups, "curLapTime", 0));
  REMPS_ASSIGN_OR_RETURN(s.distance_from_start,
                         NumberOr(groups, "distFromStart", 0));
  REMPS_ASSIGN_OR_RETURN(s.distance_raced, NumberOr(groups, "distRaced", 0));
  return s;
}

std::string FormatAction(const ScrAction& a) {
  std::string out;
  AppendGroup(out, "accel", a.accel);
  AppendGroup(out, "brake", a.brake);
  AppendGroup(out, "gear", a.gear);
  AppendGroup(out, "steer", a.steer);
  AppendGroup(out, "clutch", a.clutch);
  AppendGroup(out, "focus", 0.0);
  AppendGroup(out, "meta", a.restart ? 1.0 : 0.0);
  return out;
}

Result<ScrAction> ParseAction(std::string_view message) {
  REMPS_ASSIGN_OR_RETURN(const std::vector<Group> groups, ParseGroups(message));
  ScrAction a;
  REMPS_ASSIGN_OR_RETURN(const int meta, IntegerOr(groups, "meta", 0));
  a.restart = meta == 1;
  // A restart request needs no driving commands (some clients send none).
  if (a.restart && Find(groups, "accel") == nullptr) return a;
  REMPS_ASSIGN_OR_RETURN(a.accel, Number(groups, "accel"));
  REMPS_ASSIGN_OR_RETURN(a.brake, Number(groups, "brake"));
  REMPS_ASSIGN_OR_RETURN(a.steer, Number(groups, "steer"));
  REMPS_ASSIGN_OR_RETURN(a.clutch, NumberOr(groups, "clutch", 0));
  REMPS_ASSIGN_OR_RETURN(a.gear, IntegerOr(groups, "gear", 1));
  return a;
}

}  // namespace remps
