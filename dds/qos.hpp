#pragma once

// One place for the QoS of each topic, so the writer in motiond and every reader agree.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace motion::dds::qos {

/// motiond/state: reliable (a recorder gets every batch), volatile, keep-last; never blocks.
eprosima::fastdds::dds::DataWriterQos state_writer();
/// A reader of motiond/state. `reliable` for recording; best effort for a glance at status.
eprosima::fastdds::dds::DataReaderQos state_reader(bool reliable, int depth);

/// motiond/stats: reliable, transient-local, last one kept, so a new client sees it at once.
eprosima::fastdds::dds::DataWriterQos stats_writer();
eprosima::fastdds::dds::DataReaderQos stats_reader();

/// motiond/events: reliable, transient-local, keep-last `history` (the late joiner's share).
eprosima::fastdds::dds::DataWriterQos events_writer(int history);
eprosima::fastdds::dds::DataReaderQos events_reader(int history);

/// motiond/command: reliable, volatile, keep-last `depth`.
eprosima::fastdds::dds::DataWriterQos request_writer(int depth);
eprosima::fastdds::dds::DataReaderQos request_reader(int depth);

/// motiond/reply: reliable, transient-local, keep-last `depth`. Transient-local because the
/// daemon's writer may match a new client's reader only after the client's first command
/// arrived; the reply then still reaches it.
eprosima::fastdds::dds::DataWriterQos reply_writer(int depth);
eprosima::fastdds::dds::DataReaderQos reply_reader(int depth);

/// rt/joint_states: ROS 2's default profile (reliable, volatile, keep-last 10).
eprosima::fastdds::dds::DataWriterQos joint_states_writer();

}  // namespace motion::dds::qos
