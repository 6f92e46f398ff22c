#include "common/transport/dds/shared_memory_files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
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
  EXPECT_FALSE(IsDomainPortFile("fastrtps_port8167_el", 3));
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
       {"fastrtps_port8150", "sem.fastrtps_port8150_mutex",
        "fastrtps_port8166", "fastrtps_port7900", "fastrtps_0f01a2b3",
        "fastrtps_port8167"}) {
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

TEST_F(SharedMemoryFilesDirTest, AMissingDirectoryRemovesNothing) {
  EXPECT_TRUE(RemoveUnusedDomainPorts(3, dir_ / "absent").empty());
}

}  // namespace
}  // namespace remps
