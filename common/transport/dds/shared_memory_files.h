// The files Fast DDS keeps in /dev/shm for the participants of one DDS domain
// on this machine, and their removal once nothing uses them.
//
// Every participant listens on shared-memory ports numbered like its UDP
// ports (7400 + 250·domain + offset), each a file "fastrtps_port<N>" with a
// mutex "sem.fastrtps_port<N>_mutex" and a lock file its listener holds
// (flock) while it lives: "fastrtps_port<N>_el" (one listener, a
// participant's own ports) or "_sl" (shared, the discovery port). A
// participant removes its ports when it is deleted, but not always: one
// killed with SIGKILL cannot, and a port that a departing participant reopens
// to say goodbye to one already gone, or that Fast DDS's health check marked
// unhealthy under load, is left for good.

#ifndef REMPS_COMMON_TRANSPORT_DDS_SHARED_MEMORY_FILES_H_
#define REMPS_COMMON_TRANSPORT_DDS_SHARED_MEMORY_FILES_H_

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace remps {

// Whether `name` (a file name in /dev/shm) is a port file, port mutex or
// port lock file of a participant on `domain_id`.
bool IsDomainPortFile(const std::string& name, uint32_t domain_id);

// Removes from `shm_dir` the port files and mutexes of `domain_id` that no
// running process has mapped (read from /proc/*/maps), and its lock files and
// id claims that no process holds; returns the names removed. Call it when
// every participant of the domain on this machine has ended: a port no process
// maps is one nobody listens on or writes to.
std::vector<std::string> RemoveUnusedDomainPorts(
    uint32_t domain_id, const std::filesystem::path& shm_dir = "/dev/shm");

// Whether `name` is a data-sharing file ("fast_datasharing_<GUID prefix>_
// <entity>": a writer's pool or a reader's notification segment) of a
// participant of process `pid`. A GUID prefix holds the low 16 bits of its
// process's id (bytes 4 and 5), so a match is a candidate, not a proof.
bool IsDataSharingFileOf(const std::string& name, int64_t pid);

// Removes from `shm_dir` the data-sharing files of participants of the
// processes `pids` (ended: a launcher's children) that no running process has
// mapped; returns the names removed. A participant removes its own when it is
// deleted; one killed with SIGKILL leaves them, and nothing else (not
// `fastdds shm clean`) does.
std::vector<std::string> RemoveDataSharingFilesOf(
    const std::vector<int64_t>& pids,
    const std::filesystem::path& shm_dir = "/dev/shm");

// The lowest participant id on `domain_id` whose two unicast ports (discovery
// 7410 + 250·domain + 2·id, data one above) have no lock file in `shm_dir`,
// live or left behind; nothing if all 120 ids of the domain have one.
//
// Why: Fast DDS gives a new participant the lowest id whose ports it can
// lock, and a participant killed with SIGKILL leaves its ports lockable. The
// other participants keep the dead one's port segments mapped and may go on
// writing into them after the newcomer has replaced them with its own, so
// the newcomer never hears them: a restarted role that never rejoins its
// run. An id no participant has held since the last clean-up avoids that.
std::optional<uint32_t> ParticipantIdClearOfOldPorts(
    uint32_t domain_id, const std::filesystem::path& shm_dir = "/dev/shm");

// A participant id of one domain on this machine, claimed for the lifetime of
// this object: a lock (flock) on "remps_participant_<domain>_<id>.claim" in
// `shm_dir`, taken before the participant is created and given up after it
// is deleted.
//
// Why: ParticipantIdClearOfOldPorts() alone is a check, not a reservation.
// Two participants created at once — two of one process, or several
// processes started together — see the same lowest id free (its ports' lock
// files appear only once the first participant is up), and the second is
// refused or takes ports the first one listens on. A claim makes the choice
// atomic: an id is chosen only by whoever holds its lock.
class ParticipantIdClaim {
 public:
  // The lowest id that ParticipantIdClearOfOldPorts() would give and that
  // nobody has claimed; nothing if there is none.
  static std::unique_ptr<ParticipantIdClaim> ClaimClearId(
      uint32_t domain_id, const std::filesystem::path& shm_dir = "/dev/shm");
  // Removes the claim file and releases the lock.
  ~ParticipantIdClaim();
  ParticipantIdClaim(const ParticipantIdClaim&) = delete;
  ParticipantIdClaim& operator=(const ParticipantIdClaim&) = delete;

  uint32_t id() const { return id_; }

 private:
  ParticipantIdClaim(uint32_t id, int fd, std::filesystem::path path)
      : id_(id), fd_(fd), path_(std::move(path)) {}

  uint32_t id_;
  int fd_;
  std::filesystem::path path_;
};

// Whether `name` is a claim file of `domain_id` (ParticipantIdClaim).
bool IsDomainClaimFile(const std::string& name, uint32_t domain_id);

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_SHARED_MEMORY_FILES_H_
