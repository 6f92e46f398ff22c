#include "common/racing/torcs_track.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "common/torcs/torcs_params.h"

namespace remps {
namespace {

using tinyxml2::XMLElement;

// A number attribute <attnum name=…> of `section` in SI units (m, rad), as
// TORCS converts it; nullopt if absent.
Result<std::optional<double>> Si(XMLElement* section, const std::string& name,
                                 const std::string& where) {
  XMLElement* e = TorcsChild(section, "attnum", name);
  if (e == nullptr) return std::optional<double>();
  const char* text = e->Attribute("val");
  char* end = nullptr;
  const double value = text ? std::strtod(text, &end) : NAN;
  if (text == nullptr || end == text || !std::isfinite(value)) {
    return InvalidArgumentError(where + ": '" + name + "' is not a number");
  }
  const std::string unit = e->Attribute("unit") ? e->Attribute("unit") : "";
  if (unit.empty() || unit == "m" || unit == "rad") return std::optional(value);
  if (unit == "deg") return std::optional(value * std::numbers::pi / 180);
  if (unit == "ft") return std::optional(value * 0.3048);
  if (unit == "km") return std::optional(value * 1000);
  if (unit == "cm") return std::optional(value / 100);
  return InvalidArgumentError(where + ": '" + name + "' has the unit '" + unit +
                              "', which is not read");
}

// How many pieces TORCS builds a segment of (its elevation profile's steps,
// which also shape a spiral): `profil steps`, or one per `profil steps
// length` of the segment (or of the main track) plus one; one for a linear
// profile.
Result<int> ProfileSteps(XMLElement* segment, double global_step_length,
                         double radius, double end_radius, double arc,
                         const std::string& where) {
  XMLElement* profile = TorcsChild(segment, "attstr", "profil");
  if (profile && profile->Attribute("val") &&
      std::string(profile->Attribute("val")) != "spline") {
    return 1;
  }
  REMPS_ASSIGN_OR_RETURN(const auto steps, Si(segment, "profil steps", where));
  if (steps && *steps > 1) return static_cast<int>(*steps);
  REMPS_ASSIGN_OR_RETURN(const auto step_length,
                         Si(segment, "profil steps length", where));
  const double lg = step_length.value_or(global_step_length);
  if (lg <= 0) return 1;
  const double length = (radius + end_radius) / 2 * arc;
  return static_cast<int>(length / lg) + 1;
}

// The circular pieces (radius, angle in radians) TORCS makes of a turn whose
// radius goes from `radius` to `end_radius` over `steps` pieces: the radius
// steps evenly and the pieces share one length, scaled so that they turn by
// `arc` in all (with one piece, TORCS turns by the mean radius's length over
// the start radius instead, and so does this).
std::vector<std::pair<double, double>> TurnSteps(double radius,
                                                 double end_radius, double arc,
                                                 int steps) {
  if (end_radius == radius) return {{radius, arc}};
  const double length = (radius + end_radius) / 2 * arc;
  double piece = length / steps;
  const double dradius =
      steps > 1 ? (end_radius - radius) / (steps - 1) : end_radius - radius;
  if (steps > 1) {
    double turned = 0;
    for (int k = 0; k < steps; ++k) turned += piece / (radius + k * dradius);
    piece *= arc / turned;
  }
  std::vector<std::pair<double, double>> pieces;
  for (int k = 0; k < steps; ++k) {
    const double r = radius + k * dradius;
    pieces.emplace_back(r, piece / r);
  }
  return pieces;
}

}  // namespace

Result<std::string> TorcsTrackText(const std::filesystem::path& xml) {
  tinyxml2::XMLDocument doc;
  REMPS_RETURN_IF_ERROR(LoadTorcsParams(xml, doc));
  XMLElement* root = doc.FirstChildElement("params");
  XMLElement* main = root ? TorcsChild(root, "section", "Main Track") : nullptr;
  XMLElement* segments =
      main ? TorcsChild(main, "section", "Track Segments") : nullptr;
  if (segments == nullptr) {
    return InvalidArgumentError(xml.string() +
                                ": no 'Main Track/Track Segments' section");
  }
  REMPS_ASSIGN_OR_RETURN(const auto width,
                         Si(main, "width", xml.string() + ": Main Track"));
  if (!width || *width <= 0) {
    return InvalidArgumentError(xml.string() + ": Main Track has no width");
  }
  REMPS_ASSIGN_OR_RETURN(
      const auto global_steps,
      Si(main, "profil steps length", xml.string() + ": Main Track"));
  const double global_step_length = global_steps.value_or(0);
  std::string name = xml.stem().string();
  if (XMLElement* header = TorcsChild(root, "section", "Header")) {
    if (XMLElement* n = TorcsChild(header, "attstr", "name")) {
      if (n->Attribute("val")) name = n->Attribute("val");
    }
  }
  std::ostringstream out;
  out.precision(12);
  out << "name " << name << "\nwidth " << *width << "\n";
  int count = 0;
  for (XMLElement* s = segments->FirstChildElement("section"); s != nullptr;
       s = s->NextSiblingElement("section"), ++count) {
    const std::string where =
        xml.string() + ": segment '" +
        (s->Attribute("name") ? s->Attribute("name") : "") + "'";
    XMLElement* type = TorcsChild(s, "attstr", "type");
    const std::string kind =
        type && type->Attribute("val") ? type->Attribute("val") : "";
    if (kind == "str") {
      REMPS_ASSIGN_OR_RETURN(const auto length, Si(s, "lg", where));
      if (!length || *length <= 0) {
        return InvalidArgumentError(where + ": a straight needs a length");
      }
      out << "straight " << *length << "\n";
    } else if (kind == "lft" || kind == "rgt") {
      REMPS_ASSIGN_OR_RETURN(const auto radius, Si(s, "radius", where));
      REMPS_ASSIGN_OR_RETURN(const auto end_radius, Si(s, "end radius", where));
      REMPS_ASSIGN_OR_RETURN(const auto arc, Si(s, "arc", where));
      if (!radius || !arc || *radius <= 0 || *arc <= 0) {
        return InvalidArgumentError(where +
                                    ": a turn needs a radius and an arc");
      }
      REMPS_ASSIGN_OR_RETURN(
          const int steps,
          ProfileSteps(s, global_step_length, *radius,
                       end_radius.value_or(*radius), *arc, where));
      for (const auto& [r, angle] :
           TurnSteps(*radius, end_radius.value_or(*radius), *arc, steps)) {
        out << "arc " << r << " " << angle * 180 / std::numbers::pi << " "
            << (kind == "lft" ? "left" : "right") << "\n";
      }
    } else {
      return InvalidArgumentError(where + ": unknown segment type '" + kind +
                                  "' (str, lft or rgt)");
    }
  }
  if (count == 0) return InvalidArgumentError(xml.string() + ": no segments");
  return out.str();
}

Result<Track> LoadTorcsTrack(const std::filesystem::path& xml) {
  REMPS_ASSIGN_OR_RETURN(const std::string text, TorcsTrackText(xml));
  return Track::Parse(text, xml.string());
}

std::filesystem::path InstalledTorcsTrack(const std::string& spec) {
  std::string category = "road", name = spec;
  if (const size_t slash = spec.find('/'); slash != std::string::npos) {
    category = spec.substr(0, slash);
    name = spec.substr(slash + 1);
  }
  return std::filesystem::path("/usr/share/games/torcs/tracks") / category /
         name / (name + ".xml");
}

}  // namespace remps
