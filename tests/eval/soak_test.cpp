// The soak's 60-second version (`werkbank soak --minutes 1 --window 10`; the hour is in
// docs/results.md): every stage gets its stream and produces, and the resident memory at the end is
// within 5 % of that after the first window.
#include "werkbank/eval/soak.hpp"

#include <gtest/gtest.h>

namespace werkbank::eval {
namespace {

TEST(Soak, SixtySecondsThroughEveryStageKeepTheMemoryFlat) {
  SoakOptions options;
  options.seconds = 60;
  options.window = 10;
  options.training_persons = 2;
  options.training_sequences = 2;
  auto report = run_soak(options);
  ASSERT_TRUE(report) << report.error().message;
  ASSERT_EQ(report->windows.size(), 6u);
  EXPECT_EQ(report->total(&SoakWindow::frames), 60 * 25);  // the person camera at 25 Hz
  EXPECT_EQ(report->total(&SoakWindow::replies), 4);       // utterances at 7.5 s, 22.5 s, …
  EXPECT_GT(report->total(&SoakWindow::activities), 0);    // skin, tracking, Condensation
  EXPECT_GT(report->total(&SoakWindow::actions), 0);       // part memory, action rules
  EXPECT_LE(report->memory_growth(), 0.05) << report->windows.front().rss_mb << " MB after 10 s, "
                                           << report->windows.back().rss_mb << " MB at 60 s";
}

}  // namespace
}  // namespace werkbank::eval
