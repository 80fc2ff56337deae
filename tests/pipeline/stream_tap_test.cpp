// Workbench::tap_streams and the hook of Workbench::run (what the live web view builds on):
// the tap sees every packet the symbolic layer takes, the hook runs once before each packet
// with its time, and a failing hook stops the run with its message.
#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {
namespace {

Workbench demo_workbench() {
  WorkbenchOptions o;
  o.memory = load_part_memory_options("").value();
  auto workbench = Workbench::create(o).value();
  workbench.add_source(
      JsonLinesSource::open(data_file("sessions/demo-session.jsonl").string()).value());
  return workbench;
}

TEST(StreamTap, SeesEveryObservationAndTheHookRunsBeforeEachPacketInTimeOrder) {
  auto workbench = demo_workbench();
  int tapped = 0, tables = 0;
  workbench.tap_streams([&](const Packet& p) {
    ++tapped;
    if (const auto* o = std::get_if<reasoning::Observation>(&p))
      if (o->stream == reasoning::StreamKind::table) ++tables;
  });
  std::vector<double> times;
  ASSERT_TRUE(workbench.run([&](double t) {
    times.push_back(t);
    return ok_status();
  }));
  const auto snapshot = workbench.snapshot();
  EXPECT_GT(snapshot.observations, 50);
  EXPECT_EQ(tapped, snapshot.observations);
  EXPECT_EQ(tables, snapshot.observations);  // the demo session is table images only
  EXPECT_EQ(static_cast<int>(times.size()), snapshot.observations);
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
}

TEST(StreamTap, AFailingHookStopsTheRunBeforeThatPacket) {
  auto workbench = demo_workbench();
  int calls = 0;
  const Status ran = workbench.run(
      [&](double) { return ++calls == 4 ? Status::failure("stopped by the test") : ok_status(); });
  ASSERT_FALSE(ran);
  EXPECT_EQ(ran.error().message, "stopped by the test");
  EXPECT_EQ(workbench.snapshot().observations, 3);
}

}  // namespace
}  // namespace werkbank::pipeline
