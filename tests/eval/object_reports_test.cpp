// The candidates and texts of `werkbank objects eval` (eval/object_reports.hpp) and the
// soak's lines (eval/soak_lines.hpp).
#include "werkbank/eval/object_reports.hpp"

#include <gtest/gtest.h>

#include "werkbank/eval/soak_lines.hpp"

namespace werkbank::eval {
namespace {

TEST(ObjectReports, FeatureCandidatesFollowTheSwitches) {
  perception::ObjectRecogniserOptions base;
  const auto off = feature_candidates(base, "off", "off");
  EXPECT_EQ(off.names, std::vector<std::string>{"shape"});
  const auto choose = feature_candidates(base, "choose", "on");
  EXPECT_EQ(choose.names, (std::vector<std::string>{"appearance", "texture+appearance"}));
  ASSERT_EQ(choose.options.size(), 2u);
  EXPECT_FALSE(choose.options[0].texture_features);
  EXPECT_TRUE(choose.options[1].texture_features);
  EXPECT_TRUE(choose.options[1].appearance_features);
}

TEST(ObjectReports, CrossValidationTextNamesEachFoldsChoice) {
  perception::ObjectRecogniserOptions base;
  ObjectEvaluationRun run;
  run.chosen = {1, 0};
  run.inner_accuracy = {{0.5, 0.75}, {0.8, 0.6}};
  EXPECT_EQ(cross_validation_text(2, feature_candidates(base, "off", "off"), run),
            "2-fold cross-validation inside the folder (images grouped by capture minute), "
            "features shape");
  EXPECT_EQ(cross_validation_text(2, feature_candidates(base, "choose", "off"), run),
            "2-fold cross-validation inside the folder (images grouped by capture minute); the "
            "features chosen per fold by a nested 3-fold split of its training folds:\n"
            "  fold 1: texture (inner accuracy shape 0.500, texture 0.750)\n"
            "  fold 2: shape (inner accuracy shape 0.800, texture 0.600)");
  base.judgement = false;
  EXPECT_EQ(judgement_text(base), "judgement off");
}

TEST(SoakLines, AWindowAndTheSummary) {
  SoakWindow w;
  w.t_end = 60;
  w.frames = 1500;
  w.rss_mb = 100;
  w.cpu_ms_per_frame = 2;
  EXPECT_EQ(soak_window_line(w, true),
            "{\"t\":60,\"frames\":1500,\"ms_per_frame\":0.000,\"cpu_ms_per_frame\":2.000,"
            "\"rss_mb\":100.0,\"rss_anon_mb\":0.0,\"rss_file_mb\":0.0,\"heap_mb\":0.00,"
            "\"activities\":0,\"actions\":0,\"stored\":0,\"replies\":0}");
  SoakReport report;
  report.windows = {w, w};
  report.problems = {"one"};
  report.problem_count = 1;
  const auto text = soak_summary(report, false);
  EXPECT_NE(text.find("(target: within 5 %): met\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  one\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace werkbank::eval
