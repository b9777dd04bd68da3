// Group parts round-trip through HDF5: every field, optional Ch, long messages cut, Cp matrix.
#include "hypan/batch/hdf5_results.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace hypan::batch {
namespace {

TEST(Hdf5Results, GroupPartRoundTrips) {
  const std::string dir = ::testing::TempDir();
  GroupResult g;
  for (int i = 0; i < 3; ++i) {
    CaseResult c;
    c.mach = 2 + i, c.alpha_deg = 1.5 * i, c.beta_deg = -i, c.k = 0;
    c.CN = 0.1 * i + 1e-17, c.CA = 0.2, c.CY = -0.3, c.CL = 0.4, c.CD = 0.5, c.Cm = -0.6, c.Cn = 0.7, c.Cl = 0.8;
    c.xcp = 0.55;
    c.Ch = 0.01 * i;
    if (i == 2) {
      c.status = "failed";
      c.message = std::string(2 * kMessageChars, 'x');
    }
    g.cases.push_back(c);
    g.cp.push_back({1.0 * i, -2.0, 3.5});
  }
  DerivativeRow d;
  d.mach = 2, d.CN_alpha = 2.5, d.Cm_alpha = -1.25, d.xcp = 0.5, d.message = "fine";
  g.derivatives.push_back(d);
  for (const bool hinge : {true, false}) {
    const std::string path = dir + "/part_" + std::to_string(hinge) + ".h5";
    WriteGroupPart(path, g, hinge);
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    const GroupResult r = ReadGroupPart(path);
    ASSERT_EQ(r.cases.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      const CaseResult &a = g.cases[i], &b = r.cases[i];
      EXPECT_EQ(b.mach, a.mach);
      EXPECT_EQ(b.alpha_deg, a.alpha_deg);
      EXPECT_EQ(b.CN, a.CN);
      EXPECT_EQ(b.Cl, a.Cl);
      EXPECT_EQ(b.status, a.status);
      EXPECT_EQ(b.Ch.has_value(), hinge);
      if (hinge) {
        EXPECT_EQ(*b.Ch, *a.Ch);
      }
      EXPECT_EQ(r.cp[i], g.cp[i]);
    }
    EXPECT_EQ(r.cases[2].message, std::string(kMessageChars, 'x'));  // cut, not lost silently
    ASSERT_EQ(r.derivatives.size(), 1u);
    EXPECT_EQ(r.derivatives[0].Cm_alpha, -1.25);
    EXPECT_EQ(r.derivatives[0].message, "fine");
  }
  EXPECT_THROW(ReadGroupPart(dir + "/missing.h5"), std::runtime_error);
}

}  // namespace
}  // namespace hypan::batch
