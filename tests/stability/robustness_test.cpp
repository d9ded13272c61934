// The reduced robustness study, as `maniac reproduce` calls it: every reading
// runs the same flow time, and the shares are the runs' own verdicts.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/report/robustness.hpp"

namespace maniac::report {
namespace {

const Robustness& reduced() {
  static const Robustness r = study_robustness({false, 0, 2, "test"});
  return r;
}

TEST(Robustness, EveryReadingRunsTheSameFlowTime) {
  const Robustness& r = reduced();
  ASSERT_EQ(r.runs.size(), 12u);  // the default and each factor varied alone
  EXPECT_EQ(r.flow_time, 6.25);
  for (const ReadingRun& run : r.runs) {
    EXPECT_TRUE(run.error.empty()) << run.reading.label() << ": " << run.error;
    ASSERT_EQ(run.t.size(), 50u) << run.reading.label();  // every 1/8 to 6.25
    EXPECT_EQ(run.ratio1.size(), run.t.size());
    EXPECT_EQ(run.ratio2.size(), run.t.size());
    EXPECT_DOUBLE_EQ(run.t.back(), 6.25);
  }
}

TEST(Robustness, SharesCountTheRunsVerdicts) {
  const Robustness& r = reduced();
  ASSERT_EQ(r.overall.size(), r.statements.size());
  for (std::size_t s = 0; s < r.statements.size(); ++s) {
    int pass = 0;
    for (const ReadingRun& run : r.runs) pass += run.pass[s];
    EXPECT_EQ(r.overall[s].pass, pass);
    EXPECT_EQ(r.overall[s].total, static_cast<int>(r.runs.size()));
    for (const FactorShares& f : r.factors) {
      int total = 0, passed = 0;
      for (const auto& row : f.shares) total += row[s].total, passed += row[s].pass;
      EXPECT_EQ(total, r.overall[s].total) << f.factor;  // every reading has one value of each factor
      EXPECT_EQ(passed, r.overall[s].pass) << f.factor;
    }
  }
}

TEST(Robustness, TheDefaultReadingIsProblem1AsTheSceneRunsIt) {
  // The first reading is the scene's own: its minimum is where the native run puts it.
  const ReadingRun& base = reduced().runs.front();
  EXPECT_EQ(base.reading.label(), Reading{}.label());
  EXPECT_GT(base.t_min, 3.5);
  EXPECT_LT(base.t_min, 5.0);
  EXPECT_TRUE(base.pass[0]);  // the prominence sets the gas moving sideways at once
  const std::string md = robustness_markdown(reduced());
  EXPECT_NE(md.find("### Robust findings"), std::string::npos);
  EXPECT_NE(md.find("### Verdicts"), std::string::npos);
  EXPECT_NE(md.find("measured: range over the readings"), std::string::npos);
}

TEST(Robustness, TheFreeSurfaceReadingCountsFewerPointsInTheSameMotion) {
  // gas.free_surface = "excluded" leaves the motion alone (tests/sim/surface_test.cpp)
  // and changes what E1/E2 counts: its curve is not the default's.
  const Robustness& r = reduced();
  const ReadingRun* excluded = nullptr;
  for (const ReadingRun& run : r.runs)
    if (run.reading.surface == "excluded") excluded = &run;
  ASSERT_NE(excluded, nullptr);
  Reading expected;
  expected.surface = "excluded";
  EXPECT_EQ(excluded->reading.label(), expected.label());  // the only factor changed
  const ReadingRun& base = r.runs.front();
  ASSERT_EQ(excluded->ratio1.size(), base.ratio1.size());
  int differ = 0;
  for (std::size_t i = 0; i < base.ratio1.size(); ++i) differ += excluded->ratio1[i] != base.ratio1[i];
  EXPECT_GT(differ, 40);  // of 50 grid times
  bool listed = false;
  for (const FactorShares& f : r.factors) listed = listed || f.factor == "free surface";
  EXPECT_TRUE(listed);
}

TEST(Robustness, TheDtBandHoldsTheDefaultRun) {
  const Robustness& r = reduced();
  const Band band = ratio_band(r, 1, differs_in_dt_alone);
  const ReadingRun& base = r.runs.front();
  ASSERT_EQ(band.t.size(), base.t.size());
  bool wider = false;
  for (std::size_t i = 0; i < band.t.size(); ++i) {
    EXPECT_LE(band.low[i], base.ratio1[i]);
    EXPECT_GE(band.high[i], base.ratio1[i]);
    wider = wider || band.high[i] > band.low[i];
  }
  EXPECT_TRUE(wider);  // dt = 1/32 and 1/8 do not give the same curve
}

}  // namespace
}  // namespace maniac::report
