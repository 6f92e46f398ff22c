// DDS Security with the material `remps security init` makes: an authenticated
// learner's parameters reach an authenticated actor; an actor's identity may
// not publish parameters, assignments or applied configurations (so a
// compromised actor cannot steer θ or ω); a participant without certificates,
// or with material of another CA, a wrong key or tampered permissions, cannot
// take part. Each case on a domain of its own, over shared memory.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "common/base/status_matchers.h"
#include "common/transport/dds/actor_identities.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_bus.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topics.h"
#include "remps_topicsPubSubTypes.h"
#include "tests/run_files.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() /
            ("remps_security_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    // Two independent sets of material: the run's, and an outsider's.
    for (const char* name : {"run", "other"}) {
      const std::string command = std::string("bash ") + REMPS_SECURITY_SCRIPT +
                                  " init " + (root_ / name).string() +
                                  " --actors 1 > /dev/null";
      ASSERT_EQ(std::system(command.c_str()), 0) << command;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  Result<std::unique_ptr<DdsParticipant>> Join(const std::string& identity,
                                               const fs::path& dir = root_ /
                                                                     "run") {
    return DdsParticipant::Create(
        domain_, REMPS_DDS_PROFILES, "remps_shm",
        SecurityIdentity{.dir = dir, .identity = identity});
  }

  static fs::path root_;
  const uint32_t domain_ = static_cast<uint32_t>(ReserveTestDomain());
};
fs::path SecurityTest::root_;

wire::ParameterUpdate Parameters() {
  wire::ParameterUpdate update;
  ToWire(ParameterMessage{.run_id = "sec", .version = 3, .theta = {0.5, -1}},
         update);
  return update;
}

// The roles of a run started at once join one after another: no two of the
// configurator, the learner and the first eight actors share a join time.
TEST(SecuredJoinOffsetTest, RolesStartedAtOnceJoinApart) {
  std::set<int64_t> offsets;
  std::vector<std::string> identities = {"configurator", "learner"};
  for (int k = 0; k < 8; ++k)
    identities.push_back("actor-" + std::to_string(k));
  for (const std::string& identity : identities)
    offsets.insert(SecuredJoinOffset(identity).count());
  EXPECT_EQ(offsets.size(), identities.size());
  EXPECT_EQ(SecuredJoinOffset("configurator").count(), 0);
  EXPECT_LT(SecuredJoinOffset("learner"), SecuredJoinOffset("actor-0"));
  EXPECT_EQ(SecuredJoinOffset("actor-9"), SecuredJoinOffset("actor-1"));
  EXPECT_EQ(SecuredJoinOffset("monitor").count(), 0);
}

TEST_F(SecurityTest, KeysArePrivateAndTheMaterialIsComplete) {
  const fs::path dir = root_ / "run";
  for (const char* identity :
       {"learner", "configurator", "monitor", "actor-0"}) {
    const auto key = dir / identity / "key.pem";
    ASSERT_TRUE(fs::exists(key)) << key;
    EXPECT_EQ(fs::status(key).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write)
        << key;
    EXPECT_TRUE(fs::exists(dir / identity / "permissions.p7s"));
  }
  EXPECT_EQ(
      fs::status(dir / "ca" / "identity_ca.key").permissions() & fs::perms::all,
      fs::perms::owner_read | fs::perms::owner_write);
  // add-actor extends the material; an existing identity is not overwritten.
  const std::string add = std::string("bash ") + REMPS_SECURITY_SCRIPT +
                          " add-actor " + dir.string() + " 7 > /dev/null";
  EXPECT_EQ(std::system(add.c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "actor-7" / "cert.pem"));
  EXPECT_NE(std::system(add.c_str()), 0);
}

TEST_F(SecurityTest, AuthenticatedRolesExchangeData) {
  auto learner = Join("learner");
  auto actor = Join("actor-0");
  ASSERT_TRUE(learner.has_value()) << learner.error().message();
  ASSERT_TRUE(actor.has_value()) << actor.error().message();
  auto writer = (*learner)->CreateWriter<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  auto reader = (*actor)->CreateReader<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  ASSERT_TRUE(writer.has_value()) << writer.error().message();
  ASSERT_TRUE(reader.has_value()) << reader.error().message();
  ASSERT_TRUE(WaitFor([&] { return (*writer)->matched_readers() == 1; }, 20s));
  ASSERT_TRUE((*writer)->Write(Parameters()).has_value());
  wire::ParameterUpdate got;
  EXPECT_TRUE(WaitFor([&] { return (*reader)->Take(got); }, 10s));
  EXPECT_EQ(got.version(), 3u);
}

TEST_F(SecurityTest, AnActorCannotSteerThetaOrOmega) {
  auto actor = Join("actor-0");
  ASSERT_TRUE(actor.has_value()) << actor.error().message();
  EXPECT_THAT((*actor)->CreateWriter<wire::ParameterUpdatePubSubType>(
                  topics::kParameters, topics::kLatestProfile),
              HasError(ErrorCode::kPermissionDenied,
                       "'actor-0' may not publish 'remps_parameters'"));
  EXPECT_THAT((*actor)->CreateWriter<wire::WorkAssignmentPubSubType>(
                  topics::kAssignments, topics::kCommandProfile),
              HasError(ErrorCode::kPermissionDenied));
  EXPECT_THAT((*actor)->CreateWriter<wire::AppliedConfigurationPubSubType>(
                  topics::kConfigurations, topics::kLatestProfile),
              HasError(ErrorCode::kPermissionDenied));
  // What an actor does is allowed.
  EXPECT_TRUE((*actor)
                  ->CreateWriter<wire::TransitionBatchPubSubType>(
                      topics::kTransitions, topics::kStreamProfile)
                  .has_value());
  // The monitor only reads.
  auto monitor = Join("monitor");
  ASSERT_TRUE(monitor.has_value()) << monitor.error().message();
  EXPECT_THAT((*monitor)->CreateWriter<wire::ProcessReportPubSubType>(
                  topics::kStatus, topics::kCommandProfile),
              HasError(ErrorCode::kPermissionDenied));
  EXPECT_TRUE((*monitor)
                  ->CreateReader<wire::ProcessReportPubSubType>(
                      topics::kStatus, topics::kCommandProfile)
                  .has_value());
}

TEST_F(SecurityTest, AParticipantWithoutCertificatesNeverMatches) {
  auto learner = Join("learner");
  ASSERT_TRUE(learner.has_value()) << learner.error().message();
  auto writer = (*learner)->CreateWriter<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  ASSERT_TRUE(writer.has_value());
  auto stranger =
      DdsParticipant::Create(domain_, REMPS_DDS_PROFILES, "remps_shm");
  ASSERT_TRUE(stranger.has_value());
  auto reader = (*stranger)->CreateReader<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  ASSERT_TRUE(reader.has_value());
  // A secured actor matches within the bound; the stranger never does.
  auto actor = Join("actor-0");
  ASSERT_TRUE(actor.has_value());
  auto actor_reader = (*actor)->CreateReader<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  ASSERT_TRUE(WaitFor([&] { return (*writer)->matched_readers() >= 1; }, 20s));
  ASSERT_TRUE((*writer)->Write(Parameters()).has_value());
  wire::ParameterUpdate got;
  ASSERT_TRUE(WaitFor([&] { return (*actor_reader)->Take(got); }, 10s));
  EXPECT_EQ((*writer)->matched_readers(), 1u);
  EXPECT_FALSE((*reader)->Take(got));
}

// A participant of another run's material (its own CAs, so it can be
// created) fails the handshake with each of the run's participants. Each
// failed handshake is counted by the side that refused it (the one that
// received the other's credentials), so the three counts add up to at least
// the two handshakes; an authenticated peer is not counted.
TEST_F(SecurityTest, AParticipantOfAnotherCaIsCountedAsRefused) {
  auto learner = Join("learner");
  ASSERT_TRUE(learner.has_value()) << learner.error().message();
  auto insider = Join("actor-0");
  ASSERT_TRUE(insider.has_value()) << insider.error().message();
  auto writer = (*learner)->CreateWriter<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  auto reader = (*insider)->CreateReader<wire::ParameterUpdatePubSubType>(
      topics::kParameters, topics::kLatestProfile);
  ASSERT_TRUE(writer.has_value() && reader.has_value());
  ASSERT_TRUE(WaitFor([&] { return (*writer)->matched_readers() == 1; }, 10s));
  EXPECT_EQ((*learner)->refused_participants(), 0u);
  EXPECT_EQ((*insider)->refused_participants(), 0u);
  auto outsider = Join("actor-0", root_ / "other");
  ASSERT_TRUE(outsider.has_value()) << outsider.error().message();
  const auto refused = [&] {
    return (*learner)->refused_participants() +
           (*insider)->refused_participants() +
           (*outsider)->refused_participants();
  };
  EXPECT_TRUE(WaitFor([&] { return refused() >= 2; }, 10s))
      << "refused so far: " << refused();
  EXPECT_EQ((*writer)->matched_readers(), 1);
}

TEST_F(SecurityTest, ForeignWrongOrTamperedMaterialCannotJoin) {
  // A certificate of another CA against this run's CAs.
  const fs::path mixed = root_ / "mixed";
  fs::remove_all(mixed);
  fs::copy(root_ / "run", mixed, fs::copy_options::recursive);
  constexpr auto kReplace =
      fs::copy_options::recursive | fs::copy_options::overwrite_existing;
  fs::copy(root_ / "other" / "actor-0", mixed / "actor-0", kReplace);
  EXPECT_THAT(Join("actor-0", mixed), HasError(ErrorCode::kPermissionDenied));
  // The right certificate with another key.
  fs::copy(root_ / "run" / "actor-0", mixed / "actor-0", kReplace);
  fs::copy_file(root_ / "other" / "actor-0" / "key.pem",
                mixed / "actor-0" / "key.pem",
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(Join("actor-0", mixed), HasError(ErrorCode::kPermissionDenied));
  // Permissions edited after signing: an actor granting itself the parameters.
  fs::copy(root_ / "run" / "actor-0", mixed / "actor-0", kReplace);
  {
    std::ifstream in(mixed / "actor-0" / "permissions.p7s");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const size_t at = text.find("remps_transitions");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, std::string("remps_transitions").size(),
                 "remps_parameters");
    std::ofstream(mixed / "actor-0" / "permissions.p7s") << text;
  }
  EXPECT_THAT(Join("actor-0", mixed), HasError(ErrorCode::kPermissionDenied));
  // A certificate of this run's CA, for the right name and key, but expired
  // (valid in 2020 only), made with `openssl ca` and explicit dates. The same
  // recipe with dates that hold joins: the dates alone refuse it.
  const fs::path ca = root_ / "dated-ca";
  fs::create_directories(ca);
  std::ofstream(ca / "ca.cnf")
      << "[ca]\ndefault_ca = d\n[d]\ndatabase = " << (ca / "index.txt").string()
      << "\nnew_certs_dir = " << ca.string()
      << "\nserial = " << (ca / "serial").string()
      << "\ndefault_md = sha256\npolicy = p\nunique_subject = no\n"
         "[p]\ncountryName = optional\norganizationName = optional\n"
         "commonName = supplied\n[v3]\nbasicConstraints = CA:FALSE\n"
         "keyUsage = critical,digitalSignature,keyAgreement\n";
  std::ofstream(ca / "index.txt");
  std::ofstream(ca / "serial") << "01\n";
  const auto dated = [&](const std::string& start, const std::string& end) {
    fs::copy(root_ / "run" / "actor-0", mixed / "actor-0", kReplace);
    const fs::path own = mixed / "actor-0";
    const std::string command =
        "openssl req -new -key " + (own / "key.pem").string() +
        " -subj /C=ES/O=remps/CN=actor-0 -out " + (ca / "c.csr").string() +
        " 2>/dev/null && openssl ca -batch -config " +
        (ca / "ca.cnf").string() + " -cert " +
        (mixed / "ca" / "identity_ca.pem").string() + " -keyfile " +
        (mixed / "ca" / "identity_ca.key").string() + " -in " +
        (ca / "c.csr").string() + " -out " + (own / "cert.pem").string() +
        " -startdate " + start + " -enddate " + end +
        " -extensions v3 > /dev/null 2>&1";
    return std::system(command.c_str()) == 0;
  };
  ASSERT_TRUE(dated("20200101000000Z", "20991231000000Z"));
  EXPECT_TRUE(Join("actor-0", mixed).has_value());
  ASSERT_TRUE(dated("20200101000000Z", "20210101000000Z"));
  EXPECT_THAT(Join("actor-0", mixed), HasError(ErrorCode::kPermissionDenied));
  // An identity the material does not have.
  EXPECT_THAT(Join("actor-5"),
              HasError(ErrorCode::kNotFound, "remps security add-actor"));
  fs::remove_all(mixed);
}

// A secured participant's GUID prefix begins with its certificate's subject
// hash (the handshake checks it), so the learner can tell which actor sent a
// message: a copy of actor-0's credential filed as actor-7 is still actor 0.
TEST_F(SecurityTest, AParticipantIsTheActorItsCertificateNames) {
  const auto identities = ActorIdentities::Load(root_ / "run");
  ASSERT_TRUE(identities.has_value()) << identities.error().message();
  EXPECT_EQ(identities->size(), 1u);  // actor-0
  auto actor = Join("actor-0");
  auto learner = Join("learner");
  ASSERT_TRUE(actor.has_value() && learner.has_value());
  const auto head = AuthenticatedPrefixHead(root_ / "run/actor-0/cert.pem");
  ASSERT_TRUE(head.has_value()) << head.error().message();
  EXPECT_TRUE(std::equal(head->begin(), head->end(), (*actor)->id().begin()));
  EXPECT_EQ(identities->ActorOf((*actor)->id()), 0u);
  EXPECT_EQ(identities->ActorOf((*learner)->id()), std::nullopt);
  // The credential copied under another actor's name.
  const fs::path copied = root_ / "copied";
  fs::remove_all(copied);
  fs::copy(root_ / "run", copied, fs::copy_options::recursive);
  fs::rename(copied / "actor-0", copied / "actor-7");
  auto impostor = Join("actor-7", copied);
  ASSERT_TRUE(impostor.has_value()) << impostor.error().message();
  EXPECT_EQ(identities->ActorOf((*impostor)->id()), 0u);
  fs::remove_all(copied);
  EXPECT_THAT(
      AuthenticatedPrefixHead(root_ / "run" / "governance.xml"),
      HasError(ErrorCode::kInvalidArgument, "holds no PEM certificate"));
}

// A private key other users can read, or a directory every user can write
// (where the key could be replaced), is refused before DDS sees it.
TEST_F(SecurityTest, AKeyOthersCanReachIsRefused) {
  const fs::path loose = root_ / "loose";
  fs::remove_all(loose);
  fs::copy(root_ / "run", loose, fs::copy_options::recursive);
  const fs::path key = loose / "actor-0" / "key.pem";
  fs::permissions(key, fs::perms(0666));
  EXPECT_THAT(Join("actor-0", loose),
              HasError(ErrorCode::kPermissionDenied,
                       "private key '" + key.string() +
                           "' has mode 0666: users other than its owner"));
  fs::permissions(key, fs::perms(0640));
  EXPECT_THAT(Join("actor-0", loose),
              HasError(ErrorCode::kPermissionDenied, "has mode 0640"));
  fs::permissions(key, fs::perms(0600));
  fs::permissions(loose / "actor-0", fs::perms(0777));
  EXPECT_THAT(Join("actor-0", loose),
              HasError(ErrorCode::kPermissionDenied,
                       "has mode 0777: every user can replace the identity"));
  fs::permissions(loose / "actor-0", fs::perms(0700));
  EXPECT_TRUE(Join("actor-0", loose).has_value());
  fs::remove_all(loose);
}

}  // namespace
}  // namespace remps
