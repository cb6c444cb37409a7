// A ROS 2 style subscriber to rt/joint_states, built from the ROS 2 message definitions only.

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <chrono>
#include <cmath>

#include "dds_fixture.hpp"
#include "ros2_joint_statePubSubTypes.h"

namespace motion::dds::testing {
namespace {

namespace fdds = eprosima::fastdds::dds;

TEST_F(DdsTest, JointStatesAreReadableWithTheRos2Definitions) {
  TelemetryConfig t = fast_stats();
  t.joint_states_rate_hz = 100.0;
  t.frame_id = "base";
  start_daemon(t);

  Participant ros(participant_config(domain_, "ros2_reader"));
  fdds::TypeSupport type(new sensor_msgs::msg::JointStatePubSubType());
  ASSERT_EQ(type.get_type_name(), "sensor_msgs::msg::dds_::JointState_");
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;  // what `ros2 topic echo` asks for
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  fdds::DataReader* reader = ros.subscriber()->create_datareader(ros.topic("rt/joint_states", type), qos);
  ASSERT_NE(reader, nullptr);

  std::vector<sensor_msgs::msg::JointState> got;
  ASSERT_TRUE(eventually([&] {
    sensor_msgs::msg::JointState js;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&js, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) got.push_back(js);
    }
    return got.size() >= 30;
  }));

  const auto wall_now = std::chrono::system_clock::now().time_since_epoch();
  std::int64_t previous_ns = 0;
  for (const auto& js : got) {
    EXPECT_EQ(js.name(), (std::vector<std::string>{"shoulder", "elbow"}));
    EXPECT_EQ(js.position().size(), 2u);
    EXPECT_EQ(js.velocity().size(), 2u);
    EXPECT_EQ(js.effort().size(), 2u);
    for (double x : js.position()) EXPECT_TRUE(std::isfinite(x));
    EXPECT_EQ(js.header().frame_id(), "base");
    EXPECT_LT(js.header().stamp().nanosec(), 1'000'000'000u);
    const std::int64_t ns = std::int64_t{js.header().stamp().sec()} * 1'000'000'000 + js.header().stamp().nanosec();
    // Stamps are wall-clock time (what ROS 2 tools show), taken within this test's run.
    EXPECT_LT(std::abs(std::chrono::nanoseconds(ns).count() - std::chrono::duration_cast<std::chrono::nanoseconds>(wall_now).count()),
              std::int64_t{60} * 1'000'000'000);
    // 100 Hz on a 1 kHz cycle grid: stamps step by whole multiples of 10 ms of t_k.
    if (previous_ns != 0) {
      const std::int64_t step = ns - previous_ns;
      EXPECT_GT(step, 0);
      EXPECT_EQ(step % 10'000'000, 0) << step;
    }
    previous_ns = ns;
  }
  ros.subscriber()->delete_datareader(reader);
}

}  // namespace
}  // namespace motion::dds::testing
