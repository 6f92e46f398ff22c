// The files Fast DDS keeps in /dev/shm for the participants of one DDS domain
// on this machine, and their removal once nothing uses them.
//
// Every participant listens on shared-memory ports numbered like its UDP
// ports (7400 + 250·domain + offset), each a file "fastrtps_port<N>" with a
// mutex "sem.fastrtps_port<N>_mutex". A participant removes its ports when it
// is deleted, but not always: one killed with SIGKILL cannot, and a port that
// a departing participant reopens to say goodbye to one already gone, or that
// Fast DDS's health check marked unhealthy under load, is left for good.

#ifndef REMPS_COMMON_TRANSPORT_DDS_SHARED_MEMORY_FILES_H_
#define REMPS_COMMON_TRANSPORT_DDS_SHARED_MEMORY_FILES_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace remps {

// Whether `name` (a file name in /dev/shm) is a port file or port mutex of a
// participant on `domain_id`.
bool IsDomainPortFile(const std::string& name, uint32_t domain_id);

// Removes from `shm_dir` the port files and mutexes of `domain_id` that no
// running process has mapped (read from /proc/*/maps); returns the names
// removed. Call it when every participant of the domain on this machine has
// ended: a port no process maps is one nobody listens on or writes to.
std::vector<std::string> RemoveUnusedDomainPorts(
    uint32_t domain_id, const std::filesystem::path& shm_dir = "/dev/shm");

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_SHARED_MEMORY_FILES_H_
