// TORCS's XML "params" documents — car setups, race files, results, track
// files — read with tinyxml2. Sections nest (<section name=…>) and hold
// <attnum name=… val=… [unit=… min=… max=…]/> and <attstr name=… val=…/>.
//
// What tinyxml2 cannot read is dropped before parsing, as it means nothing to
// remps: the <?xml-stylesheet?> of results files (tinyxml2 takes a
// declaration only first), and a DOCTYPE with an internal subset of entity
// declarations (track files) together with references to those entities
// (shared surface definitions).

#ifndef REMPS_COMMON_TORCS_TORCS_PARAMS_H_
#define REMPS_COMMON_TORCS_TORCS_PARAMS_H_

#include <tinyxml2.h>

#include <filesystem>
#include <string>

#include "common/base/status.h"

namespace remps {

// Parses `file` into `doc`; fails naming the file when it cannot be read, is
// not XML, or has no <params> root.
Status LoadTorcsParams(const std::filesystem::path& file,
                       tinyxml2::XMLDocument& doc);

// The child <`tag` name="`name`"> of `parent` (tag "section", "attnum" or
// "attstr"), or nullptr.
tinyxml2::XMLElement* TorcsChild(tinyxml2::XMLElement* parent, const char* tag,
                                 const std::string& name);

}  // namespace remps

#endif  // REMPS_COMMON_TORCS_TORCS_PARAMS_H_
