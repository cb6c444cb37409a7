// DDS-Security end to end: PKI-DH, signed governance and permissions, AES-GCM. The PKI is made
// at test time by tools/make-test-pki.sh into a temporary directory.

#include <stdlib.h>

#include <filesystem>

#include "dds_fixture.hpp"

namespace motion::dds::testing {
namespace {

class SecureDdsTest : public DdsTest {
 protected:
  void SetUp() override {
    DdsTest::SetUp();
    char tmpl[] = "/tmp/motiond-pki-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    pki_ = tmpl;
    const std::string cmd = std::string(MOTION_PKI_SCRIPT) + " " + pki_ + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }

  void TearDown() override {
    DdsTest::TearDown();
    std::filesystem::remove_all(pki_);
  }

  ParticipantConfig secure(const std::string& identity) {
    ParticipantConfig c = participant_config(domain_, identity);
    c.security = SecurityConfig::from_pki_dir(pki_, identity);
    return c;
  }

  void start_secure_daemon() {
    FakeMotiond::Options o;
    o.participant = secure("motiond");
    o.telemetry = fast_stats();
    daemon_ = std::make_unique<FakeMotiond>(o);
  }

  std::string pki_;
};

TEST_F(SecureDdsTest, OperatorCanCommand) {
  start_secure_daemon();
  client_participant_ = std::make_unique<Participant>(secure("operator"));
  client_ = std::make_unique<MotionClient>(*client_participant_, MotionClient::Options{});
  ASSERT_TRUE(client_->can_command());
  ASSERT_TRUE(client_->wait_for_daemon(kDiscoveryTimeout));
  accept(command(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  EXPECT_EQ(daemon_->command_counters().accepted, 1u);
}

TEST_F(SecureDdsTest, MonitorReadsButCannotCommand) {
  start_secure_daemon();
  client_participant_ = std::make_unique<Participant>(secure("monitor"));
  client_ = std::make_unique<MotionClient>(*client_participant_, MotionClient::Options{});
  // Its own permissions refuse it a command writer...
  EXPECT_FALSE(client_->can_command());
  EXPECT_FALSE(client_->send(command(CommandKind::kEnable), 500 * rt::kNanosPerMilli).has_value());
  // ...while it reads telemetry.
  ASSERT_TRUE(client_->wait_for_daemon(kDiscoveryTimeout));
  ASSERT_TRUE(eventually([&] { return client_->latest_state().has_value(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(daemon_->command_counters().received, 0u);
  EXPECT_EQ(daemon_->commands_applied(), 0u);
  EXPECT_EQ(daemon_->group_state(), GroupState::kDisabled);
}

TEST_F(SecureDdsTest, UnauthenticatedParticipantSeesNothingAndCommandsNothing) {
  start_secure_daemon();
  // A participant without security on the same domain: it is never authenticated, so it
  // discovers nothing, reads nothing, and whatever it writes reaches nobody.
  start_client();
  EXPECT_TRUE(client_->can_command());
  EXPECT_FALSE(client_->wait_for_daemon(2 * rt::kNanosPerSecond));
  EXPECT_FALSE(client_->send(command(CommandKind::kEnable), 500 * rt::kNanosPerMilli).has_value());
  EXPECT_FALSE(client_->latest_state().has_value());
  EXPECT_FALSE(client_->latest_stats().has_value());
  EXPECT_EQ(daemon_->command_counters().received, 0u);
  EXPECT_EQ(daemon_->group_state(), GroupState::kDisabled);
}

TEST_F(SecureDdsTest, IdentityFromAnotherCaIsRejected) {
  start_secure_daemon();
  // A second, unrelated PKI: valid certificates and permissions, but not signed by motiond's CA.
  char tmpl[] = "/tmp/motiond-pki-XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string other = tmpl;
  ASSERT_EQ(std::system((std::string(MOTION_PKI_SCRIPT) + " " + other + " > /dev/null").c_str()), 0);
  ParticipantConfig c = participant_config(domain_, "operator");
  c.security = SecurityConfig::from_pki_dir(other, "operator");
  client_participant_ = std::make_unique<Participant>(c);
  client_ = std::make_unique<MotionClient>(*client_participant_, MotionClient::Options{});
  EXPECT_FALSE(client_->wait_for_daemon(2 * rt::kNanosPerSecond));
  EXPECT_FALSE(client_->send(command(CommandKind::kEnable), 500 * rt::kNanosPerMilli).has_value());
  EXPECT_EQ(daemon_->command_counters().received, 0u);
  client_.reset();
  client_participant_.reset();
  std::filesystem::remove_all(other);
}

}  // namespace
}  // namespace motion::dds::testing
