#pragma once

// Between the plain value types of dds/ and the fastddsgen wire types. Only dds/ sources and
// tests include this; the daemon sees the plain types alone. Not RT (the wire types allocate).

#include "dds/command_types.hpp"
#include "dds/telemetry_types.hpp"
#include "motiond.h"
#include "rt/event.hpp"

namespace motion::dds {

void to_wire(const CycleTelemetry& in, msg::CycleSample& out);
CycleTelemetry from_wire(const msg::CycleSample& in, GroupState group_state);
StateSample from_wire(const msg::StateBatch& in);

msg::HistogramData to_wire(const rt::Histogram& in);
HistogramSummary from_wire(const msg::HistogramData& in);
msg::SignedHistogramData to_wire(const rt::SignedHistogram& in);
SignedHistogramSummary from_wire(const msg::SignedHistogramData& in);
msg::BusDiagnostics to_wire(const BusReport& in);
BusDiagnosticsSample from_wire(const msg::BusDiagnostics& in);
msg::IdentificationStatus to_wire(const IdentificationStatus& in);
IdentificationStatus from_wire(const msg::IdentificationStatus& in);
StatsSample from_wire(const msg::Stats& in);

msg::Event to_wire(const rt::Event& in);
rt::Event from_wire(const msg::Event& in);

msg::Command to_wire(const CommandRequest& in);
CommandRequest from_wire(const msg::Command& in);

msg::Reply to_wire(const Reply& in);
Reply from_wire(const msg::Reply& in);

}  // namespace motion::dds
