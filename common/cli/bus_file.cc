#include "common/cli/bus_file.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "common/base/file_io.h"
#include "common/base/number_list.h"
#include "common/cli/command_line.h"

namespace remps {

BusAddress BusAddressOf(const BusFlags& flags, const std::string& run_id) {
  const char* environment = std::getenv("ROS_DISCOVERY_SERVER");
  const auto absolute = [](const std::string& path) {
    std::error_code error;
    return path.empty() ? std::filesystem::path()
                        : std::filesystem::absolute(path, error);
  };
  return {.domain_id = flags.domain,
          .profiles = absolute(flags.profiles),
          .participant_profile = flags.profile,
          .run_id = run_id,
          .security_dir = absolute(flags.security),
          .peers = flags.peers,
          .discovery_server = !flags.discovery_server.empty()
                                  ? flags.discovery_server
                                  : (environment ? environment : "")};
}

Status WriteBusFile(const std::filesystem::path& run_dir, const BusAddress& a) {
  std::ostringstream text;
  text << "domain " << a.domain_id << "\nprofiles " << a.profiles.string()
       << "\nparticipant_profile " << a.participant_profile << "\nrun_id "
       << a.run_id << "\n";
  if (!a.security_dir.empty())
    text << "security " << a.security_dir.string() << "\n";
  if (!a.peers.empty()) {
    text << "peers";
    for (size_t i = 0; i < a.peers.size(); ++i)
      text << (i == 0 ? " " : ",") << a.peers[i];
    text << "\n";
  }
  if (!a.discovery_server.empty())
    text << "discovery_server " << a.discovery_server << "\n";
  return WriteFileAtomically(run_dir / "bus.txt", text.str());
}

Result<BusAddress> ReadBusFile(const std::filesystem::path& run_dir) {
  const std::filesystem::path path = run_dir / "bus.txt";
  auto text = ReadRegularFile(path, 1u << 20, "bus file");
  if (!text && text.error().code() == ErrorCode::kNotFound) {
    return NotFoundError("'" + path.string() +
                         "' does not exist (is this the directory of a "
                         "distributed run?)");
  }
  if (!text) return std::unexpected(text.error());
  std::istringstream in(*text);
  std::map<std::string, std::string> values;
  for (std::string line; std::getline(in, line);) {
    const size_t space = line.find(' ');
    if (space != std::string::npos)
      values[line.substr(0, space)] = line.substr(space + 1);
  }
  for (const char* key :
       {"domain", "profiles", "participant_profile", "run_id"}) {
    if (!values.count(key) || values[key].empty())
      return InvalidArgumentError("'" + path.string() + "' has no " + key);
  }
  BusAddress address{.profiles = values["profiles"],
                     .participant_profile = values["participant_profile"],
                     .run_id = values["run_id"],
                     .security_dir = values["security"]};
  const std::optional<uint64_t> domain = ParseUnsigned(values["domain"]);
  if (!domain || *domain > 232) {
    return InvalidArgumentError("'" + path.string() + "' has a bad domain '" +
                                values["domain"] + "'");
  }
  address.domain_id = static_cast<uint32_t>(*domain);
  address.discovery_server = values["discovery_server"];
  if (!address.discovery_server.empty()) {
    const std::string problem =
        DiscoveryServerProblem(address.discovery_server);
    if (!problem.empty()) {
      return InvalidArgumentError("'" + path.string() +
                                  "': discovery_server: " + problem);
    }
  }
  std::istringstream peers(values["peers"]);
  for (std::string peer; std::getline(peers, peer, ',');)
    if (!peer.empty()) address.peers.push_back(peer);
  return address;
}

}  // namespace remps
