#include "common/torcs/torcs_files.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/torcs/torcs_params.h"

namespace remps {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// The child <section name="name"> of `parent`, or nullptr.
XMLElement* Section(XMLElement* parent, const std::string& name) {
  return TorcsChild(parent, "section", name);
}

// A path of sections below the root: "Results/Quick Race/Rank/1".
XMLElement* SectionPath(XMLElement* root,
                        const std::vector<std::string>& path) {
  XMLElement* at = root;
  for (const std::string& name : path) {
    if (at == nullptr) return nullptr;
    at = Section(at, name);
  }
  return at;
}

Result<double> Number(XMLElement* e, const char* attribute,
                      const std::string& where) {
  const char* text = e->Attribute(attribute);
  if (text == nullptr) {
    return InvalidArgumentError(where + " has no " + attribute);
  }
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || !std::isfinite(value)) {
    return InvalidArgumentError(where + ": " + attribute + " '" + text +
                                "' is not a number");
  }
  return value;
}

Status Save(XMLDocument& doc, const std::filesystem::path& file) {
  if (doc.SaveFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    return IoError("cannot write " + file.string() + ": " + doc.ErrorStr());
  }
  return OkStatus();
}

std::string Text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

const std::array<TorcsSetupParameter, kTorcsSetupDim>& TorcsSetupParameters() {
  static const std::array<TorcsSetupParameter, kTorcsSetupDim> parameters = {{
      {"rear_wing", {"Rear Wing"}, "angle"},
      {"front_wing", {"Front Wing"}, "angle"},
      {"brake_repartition", {"Brake System"}, "front-rear brake repartition"},
      {"front_antiroll_bar", {"Front Anti-Roll Bar"}, "spring"},
      {"rear_antiroll_bar", {"Rear Anti-Roll Bar"}, "spring"},
      {"front_brake_disk",
       {"Front Right Brake", "Front Left Brake"},
       "disk diameter"},
      {"rear_brake_disk",
       {"Rear Right Brake", "Rear Left Brake"},
       "disk diameter"},
  }};
  return parameters;
}

namespace {

// The ranges of the parameters in the setup document `root` of `setup_file`.
Result<std::array<TorcsRange, kTorcsSetupDim>> RangesIn(
    XMLElement* root, const std::filesystem::path& setup_file) {
  std::array<TorcsRange, kTorcsSetupDim> ranges;
  for (int k = 0; k < kTorcsSetupDim; ++k) {
    const TorcsSetupParameter& p = TorcsSetupParameters()[k];
    const std::string where = setup_file.string() + ": section '" +
                              p.sections[0] + "' attribute '" + p.attribute +
                              "'";
    XMLElement* section = Section(root, p.sections[0]);
    XMLElement* number =
        section ? TorcsChild(section, "attnum", p.attribute) : nullptr;
    if (number == nullptr) return NotFoundError(where + " is missing");
    REMPS_ASSIGN_OR_RETURN(ranges[k].min, Number(number, "min", where));
    REMPS_ASSIGN_OR_RETURN(ranges[k].max, Number(number, "max", where));
    REMPS_ASSIGN_OR_RETURN(ranges[k].value, Number(number, "val", where));
    const char* unit = number->Attribute("unit");
    ranges[k].unit = unit ? unit : "";
    if (!(ranges[k].min < ranges[k].max)) {
      return InvalidArgumentError(where + " declares min >= max");
    }
  }
  return ranges;
}

}  // namespace

Result<std::array<TorcsRange, kTorcsSetupDim>> ReadTorcsRanges(
    const std::filesystem::path& setup_file) {
  XMLDocument doc;
  REMPS_RETURN_IF_ERROR(LoadTorcsParams(setup_file, doc));
  return RangesIn(doc.FirstChildElement("params"), setup_file);
}

Result<std::array<double, kTorcsSetupDim>> WriteTorcsSetup(
    const std::filesystem::path& setup_file, std::span<const double> omega,
    const std::filesystem::path& out) {
  if (omega.size() != kTorcsSetupDim) {
    return InvalidArgumentError(
        "a TORCS setup has " + std::to_string(kTorcsSetupDim) +
        " parameters, got " + std::to_string(omega.size()));
  }
  for (int k = 0; k < kTorcsSetupDim; ++k) {
    if (!(omega[k] >= 0 && omega[k] <= 1)) {
      return OutOfRangeError(TorcsSetupParameters()[k].name +
                             " must be in [0, 1], got " + Text(omega[k]));
    }
  }
  XMLDocument doc;
  REMPS_RETURN_IF_ERROR(LoadTorcsParams(setup_file, doc));
  XMLElement* root = doc.FirstChildElement("params");
  REMPS_ASSIGN_OR_RETURN(const auto ranges, RangesIn(root, setup_file));
  std::array<double, kTorcsSetupDim> written;
  for (int k = 0; k < kTorcsSetupDim; ++k) {
    const TorcsSetupParameter& p = TorcsSetupParameters()[k];
    written[k] = ranges[k].min + omega[k] * (ranges[k].max - ranges[k].min);
    for (const std::string& name : p.sections) {
      XMLElement* section = Section(root, name);
      XMLElement* number =
          section ? TorcsChild(section, "attnum", p.attribute) : nullptr;
      if (number == nullptr) {
        return NotFoundError(setup_file.string() + ": section '" + name +
                             "' attribute '" + p.attribute + "' is missing");
      }
      number->SetAttribute("val", Text(written[k]).c_str());
    }
  }
  REMPS_RETURN_IF_ERROR(Save(doc, out));
  return written;
}

Status WriteTorcsRace(const std::filesystem::path& quickrace_template,
                      const TorcsRaceSpec& race,
                      const std::filesystem::path& out) {
  if (race.laps < 1) {
    return InvalidArgumentError("a race needs at least one lap, got " +
                                std::to_string(race.laps));
  }
  XMLDocument doc;
  REMPS_RETURN_IF_ERROR(LoadTorcsParams(quickrace_template, doc));
  XMLElement* root = doc.FirstChildElement("params");
  const auto missing = [&](const std::string& what) {
    return NotFoundError(quickrace_template.string() + ": no " + what);
  };
  XMLElement* track = SectionPath(root, {"Tracks", "1"});
  if (track == nullptr) return missing("section Tracks/1");
  XMLElement* track_name = TorcsChild(track, "attstr", "name");
  XMLElement* category = TorcsChild(track, "attstr", "category");
  if (!track_name || !category) return missing("track name or category");
  track_name->SetAttribute("val", race.track.c_str());
  category->SetAttribute("val", race.category.c_str());

  XMLElement* races = SectionPath(root, {"Races", "1"});
  XMLElement* race_name = races ? TorcsChild(races, "attstr", "name") : nullptr;
  if (race_name == nullptr) return missing("section Races/1 name");
  XMLElement* settings = Section(root, race_name->Attribute("val"));
  XMLElement* laps =
      settings ? TorcsChild(settings, "attnum", "laps") : nullptr;
  if (laps == nullptr) return missing("laps of the race");
  laps->SetAttribute("val", std::to_string(race.laps).c_str());

  XMLElement* drivers = Section(root, "Drivers");
  if (drivers == nullptr) return missing("section Drivers");
  XMLElement* focused = TorcsChild(drivers, "attstr", "focused module");
  XMLElement* focused_idx = TorcsChild(drivers, "attnum", "focused idx");
  if (!focused || !focused_idx) return missing("focused driver");
  focused->SetAttribute("val", race.robot.c_str());
  focused_idx->SetAttribute("val", "1");
  // One driver: the robot.
  while (XMLElement* driver = drivers->FirstChildElement("section")) {
    drivers->DeleteChild(driver);
  }
  XMLElement* driver = doc.NewElement("section");
  driver->SetAttribute("name", "1");
  XMLElement* idx = doc.NewElement("attnum");
  idx->SetAttribute("name", "idx");
  idx->SetAttribute("val", std::to_string(race.robot_index).c_str());
  XMLElement* module = doc.NewElement("attstr");
  module->SetAttribute("name", "module");
  module->SetAttribute("val", race.robot.c_str());
  driver->InsertEndChild(idx);
  driver->InsertEndChild(module);
  drivers->InsertEndChild(driver);
  return Save(doc, out);
}

Result<TorcsResult> ReadTorcsResult(const std::filesystem::path& results_file) {
  XMLDocument doc;
  REMPS_RETURN_IF_ERROR(LoadTorcsParams(results_file, doc));
  XMLElement* root = doc.FirstChildElement("params");
  // <section name=TRACK><section name="Results"><section name=RACE>
  //   <section name="Rank"><section name="1"> …
  for (XMLElement* track = root->FirstChildElement("section"); track != nullptr;
       track = track->NextSiblingElement("section")) {
    XMLElement* results = Section(track, "Results");
    if (results == nullptr) continue;
    for (XMLElement* race = results->FirstChildElement("section");
         race != nullptr; race = race->NextSiblingElement("section")) {
      XMLElement* first = SectionPath(race, {"Rank", "1"});
      if (first == nullptr) continue;
      const std::string where = results_file.string() + ": the winner";
      TorcsResult r;
      const auto number = [&](const char* name) -> Result<double> {
        XMLElement* e = TorcsChild(first, "attnum", name);
        if (e == nullptr) {
          return NotFoundError(where + " has no '" + std::string(name) + "'");
        }
        return Number(e, "val", where + " '" + name + "'");
      };
      REMPS_ASSIGN_OR_RETURN(const double laps, number("laps"));
      r.laps = static_cast<int>(laps);
      REMPS_ASSIGN_OR_RETURN(r.time_s, number("time"));
      REMPS_ASSIGN_OR_RETURN(r.best_lap_s, number("best lap time"));
      REMPS_ASSIGN_OR_RETURN(r.top_speed_mps, number("top speed"));
      REMPS_ASSIGN_OR_RETURN(r.damage, number("dammages"));
      return r;
    }
  }
  return NotFoundError(results_file.string() + " ranks no driver");
}

}  // namespace remps
