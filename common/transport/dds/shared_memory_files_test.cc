#include "common/transport/dds/shared_memory_files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

namespace remps {
namespace {

TEST(SharedMemoryFilesTest, KnowsTheFilesOfADomainsPorts) {
  // Domain 3 owns ports 8150 to 8399.
  EXPECT_TRUE(IsDomainPortFile("fastrtps_port8150", 3));
  EXPECT_TRUE(IsDomainPortFile("fastrtps_port8399", 3));
  EXPECT_TRUE(IsDomainPortFile("sem.fastrtps_port8167_mutex", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port8400", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port8149", 3));
  EXPECT_TRUE(IsDomainPortFile("fastrtps_port8167_el", 3));
  EXPECT_TRUE(IsDomainPortFile("fastrtps_port8150_sl", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port8400_el", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port8167_xl", 3));
  EXPECT_FALSE(IsDomainPortFile("sem.fastrtps_port8167", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port-8167", 3));
  EXPECT_FALSE(IsDomainPortFile("fastrtps_0f01a2b3c4d5e6f7", 3));
  EXPECT_FALSE(IsDomainPortFile("fast_datasharing_01.0f_2", 3));
}

class SharedMemoryFilesDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("remps_shm_files_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Touch(const std::string& name) {
    std::ofstream(dir_ / name) << std::string(4096, 'x');
  }
  bool Exists(const std::string& name) {
    return std::filesystem::exists(dir_ / name);
  }
  std::filesystem::path dir_;
};

TEST_F(SharedMemoryFilesDirTest, RemovesOnlyTheDomainsPortsNobodyMaps) {
  for (const char* name :
       {"fastrtps_port8150", "sem.fastrtps_port8150_mutex", "fastrtps_port8166",
        "fastrtps_port7900", "fastrtps_0f01a2b3", "fastrtps_port8167"}) {
    Touch(name);
  }
  // A live participant has port 8167 mapped.
  const int fd = open((dir_ / "fastrtps_port8167").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  void* mapped = mmap(nullptr, 4096, PROT_READ, MAP_SHARED, fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  close(fd);

  std::vector<std::string> removed = RemoveUnusedDomainPorts(3, dir_);
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed,
            (std::vector<std::string>{"fastrtps_port8150", "fastrtps_port8166",
                                      "sem.fastrtps_port8150_mutex"}));
  EXPECT_TRUE(Exists("fastrtps_port8167"));  // in use
  EXPECT_TRUE(Exists("fastrtps_port7900"));  // domain 2
  EXPECT_TRUE(Exists("fastrtps_0f01a2b3"));  // not a port
  munmap(mapped, 4096);

  EXPECT_EQ(RemoveUnusedDomainPorts(3, dir_),
            std::vector<std::string>{"fastrtps_port8167"});
}

TEST(SharedMemoryFilesTest, TellsADataSharingFileByItsProcess) {
  // Process 17713 is 0x4531: bytes 4 and 5 of the GUID prefix are 31 45.
  const std::string pool =
      "fast_datasharing_01.0f.78.fd.31.45.30.9a.00.00.00.00_0.0.4.3";
  EXPECT_TRUE(IsDataSharingFileOf(pool, 17713));
  EXPECT_TRUE(IsDataSharingFileOf(pool, 17713 + 65536));  // aliased
  EXPECT_FALSE(IsDataSharingFileOf(pool, 17714));
  EXPECT_FALSE(IsDataSharingFileOf("fastrtps_port8150", 17713));
  EXPECT_FALSE(IsDataSharingFileOf("fast_datasharing_01.0f.78", 17713));
  EXPECT_FALSE(IsDataSharingFileOf(
      "fast_datasharing_01.0f.78.fd.31.45.30.9a.00.00.00.00", 17713));
}

// A killed actor's pool is removed; a live participant's of an aliased pid,
// which it maps, and another process's are left.
TEST_F(SharedMemoryFilesDirTest, RemovesTheDataSharingFilesOfEndedProcesses) {
  const std::string dead_pool =
      "fast_datasharing_01.0f.78.fd.31.45.30.9a.00.00.00.00_0.0.4.3";
  const std::string dead_reader =
      "fast_datasharing_01.0f.78.fd.31.45.30.9a.01.00.00.00_0.0.8.4";
  const std::string aliased =
      "fast_datasharing_01.0f.78.fd.31.45.77.77.00.00.00.00_0.0.4.3";
  const std::string other =
      "fast_datasharing_01.0f.78.fd.32.45.52.ba.02.00.00.00_0.0.8.4";
  for (const std::string& name : {dead_pool, dead_reader, aliased, other})
    Touch(name);
  const int fd = open((dir_ / aliased).c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  void* mapped = mmap(nullptr, 4096, PROT_READ, MAP_SHARED, fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  close(fd);
  std::vector<std::string> removed = RemoveDataSharingFilesOf({17713}, dir_);
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{dead_pool, dead_reader}));
  EXPECT_TRUE(Exists(aliased));
  EXPECT_TRUE(Exists(other));
  munmap(mapped, 4096);
}

TEST_F(SharedMemoryFilesDirTest, RemovesOnlyTheLockFilesNobodyHolds) {
  for (const char* name : {"fastrtps_port8160_el", "fastrtps_port8161_el",
                           "fastrtps_port8150_sl"}) {
    Touch(name);
  }
  // A live listener holds the lock of port 8161.
  const int fd = open((dir_ / "fastrtps_port8161_el").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  std::vector<std::string> removed = RemoveUnusedDomainPorts(3, dir_);
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{"fastrtps_port8150_sl",
                                               "fastrtps_port8160_el"}));
  EXPECT_TRUE(Exists("fastrtps_port8161_el"));
  close(fd);
  EXPECT_EQ(RemoveUnusedDomainPorts(3, dir_),
            std::vector<std::string>{"fastrtps_port8161_el"});
}

TEST_F(SharedMemoryFilesDirTest, AnIdWhosePortsNoParticipantHeld) {
  // Domain 3: participant id k listens on 8160 + 2k (discovery) and 8161 + 2k.
  EXPECT_EQ(ParticipantIdClearOfOldPorts(3, dir_), 0u);
  Touch("fastrtps_port8160_el");  // id 0, alive or left by a killed one
  Touch("fastrtps_port8163_el");  // id 1's data port
  Touch("fastrtps_port8164");     // id 2's port, no listener: still free
  Touch("fastrtps_port8410_el");  // domain 4's id 0
  EXPECT_EQ(ParticipantIdClearOfOldPorts(3, dir_), 2u);
  EXPECT_EQ(ParticipantIdClearOfOldPorts(4, dir_), 1u);
  for (int id = 0; id <= 119; ++id)
    Touch("fastrtps_port" + std::to_string(8160 + 2 * id) + "_el");
  EXPECT_EQ(ParticipantIdClearOfOldPorts(3, dir_), std::nullopt);
}

TEST_F(SharedMemoryFilesDirTest, ClaimsMadeAtOnceGetDistinctIds) {
  Touch("fastrtps_port8160_el");  // id 0 is held by a participant
  auto first = ParticipantIdClaim::ClaimClearId(3, dir_);
  auto second = ParticipantIdClaim::ClaimClearId(3, dir_);
  ASSERT_TRUE(first && second);
  // Neither participant exists yet (no lock files of theirs): the check
  // alone would give both id 1.
  EXPECT_EQ(ParticipantIdClearOfOldPorts(3, dir_), 1u);
  EXPECT_EQ(first->id(), 1u);
  EXPECT_EQ(second->id(), 2u);
  EXPECT_TRUE(Exists("remps_participant_3_1.claim"));
  // A claim given up frees its id and removes its file.
  first.reset();
  EXPECT_FALSE(Exists("remps_participant_3_1.claim"));
  auto again = ParticipantIdClaim::ClaimClearId(3, dir_);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->id(), 1u);
  for (int id = 0; id <= 119; ++id)
    Touch("fastrtps_port" + std::to_string(8160 + 2 * id) + "_el");
  EXPECT_EQ(ParticipantIdClaim::ClaimClearId(3, dir_), nullptr);
}

TEST_F(SharedMemoryFilesDirTest, AClaimNobodyHoldsIsCleanedUpWithThePorts) {
  Touch("remps_participant_3_4.claim");  // left by a participant killed -9
  auto held = ParticipantIdClaim::ClaimClearId(3, dir_);
  ASSERT_TRUE(held);
  EXPECT_EQ(held->id(), 0u);
  Touch("remps_participant_4_0.claim");  // another domain's
  EXPECT_EQ(RemoveUnusedDomainPorts(3, dir_),
            std::vector<std::string>{"remps_participant_3_4.claim"});
  EXPECT_TRUE(Exists("remps_participant_3_0.claim"));
  EXPECT_TRUE(Exists("remps_participant_4_0.claim"));
}

TEST_F(SharedMemoryFilesDirTest, AMissingDirectoryRemovesNothing) {
  EXPECT_TRUE(RemoveUnusedDomainPorts(3, dir_ / "absent").empty());
}

}  // namespace
}  // namespace remps
