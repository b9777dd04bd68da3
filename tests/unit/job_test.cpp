#include "hypan/batch/job.h"

#include <gtest/gtest.h>

namespace hypan::batch {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseJobText(text, "job.toml");
  } catch (const JobError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kGood = R"(
[body]
kind = "cone"
half_angle_deg = 10.0
length = 2.0

[flow]
mach = [2.0, 3.0]
alpha_deg = {start = 0.0, stop = 4.0, step = 2.0}
beta_deg = 0.0
gamma = 1.4

[reference]
area = "base"
length = 1.5
moment_center = [1.0, 0.0, 0.0]

[method]
model = "cone-linear"
)";

TEST(Job, ParsesAllTablesAndExpandsRanges) {
  const Job j = ParseJobText(kGood, "job.toml");
  EXPECT_EQ(j.body.kind, "cone");
  EXPECT_DOUBLE_EQ(j.body.half_angle_deg, 10.0);
  EXPECT_EQ(j.flow.mach, (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(j.flow.alpha_deg, (std::vector<double>{0.0, 2.0, 4.0}));
  EXPECT_FALSE(j.reference.area.has_value());
  EXPECT_DOUBLE_EQ(*j.reference.length, 1.5);
  EXPECT_DOUBLE_EQ(j.reference.moment_center[0], 1.0);
  EXPECT_EQ(j.method.model, "cone-linear");
}

TEST(Job, CountRangeIncludesBothEnds) {
  const Job j = ParseJobText(
      "[body]\nhalf_angle_deg = 5\n[flow]\nmach = {start = 2.0, stop = 4.0, count = 5}\n", "j");
  EXPECT_EQ(j.flow.mach, (std::vector<double>{2.0, 2.5, 3.0, 3.5, 4.0}));
}

TEST(Job, UnknownKeyNamesNearestValidKeyAndLine) {
  const std::string e = ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\nalpha_dge = 1\n");
  EXPECT_NE(e.find("job.toml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("'alpha_deg'"), std::string::npos) << e;
}

TEST(Job, UnknownTableIsAnError) {
  const std::string e = ErrorOf("[bdy]\nhalf_angle_deg = 5\n");
  EXPECT_NE(e.find("job.toml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("[body]"), std::string::npos) << e;
}

TEST(Job, SubsonicMachIsRejectedAtItsLine) {
  const std::string e = ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = [2.0, 0.8]\n");
  EXPECT_NE(e.find("job.toml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("must be > 1"), std::string::npos) << e;
}

TEST(Job, ExplicitCaseListsReplaceTheCrossProduct) {
  const Job j = ParseJobText("[body]\nhalf_angle_deg = 5\n[[case]]\nmach = 2\nalpha_deg = 3\n[[case]]\nmach = 2.5\n"
                             "k = 0.1\n[[case]]\nmach = 2\nalpha_deg = -1\nbeta_deg = 2\n",
                             "job.toml");
  ASSERT_EQ(j.flow.cases.size(), 3u);
  EXPECT_EQ(j.flow.mach, (std::vector<double>{2.0, 2.5}));
  EXPECT_EQ(j.flow.k, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(j.flow.AnglesOf(2.0, 0.0), (std::vector<std::pair<double, double>>{{3.0, 0.0}, {-1.0, 2.0}}));
  EXPECT_TRUE(j.flow.AnglesOf(2.0, 0.1).empty());  // no such case: no group
  EXPECT_EQ(j.flow.AnglesOf(2.5, 0.1).size(), 1u);
  EXPECT_NE(j.flow.mach_location.find("job.toml:4:"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[[case]]\nalpha_deg = 2\n").find("needs 'mach'"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[[case]]\nmach = 2\nk = 99\n").find("job.toml:5:"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nalpha_deg = 1\n[[case]]\nmach = 2\n").find("cannot also"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\ncase = 3\n").find("unknown key"), std::string::npos);
}

TEST(Job, OtherValidationErrors) {
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 95\n[flow]\nmach = 2\n").find("(0, 90)"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n").find("[flow]"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nkind = \"cones\"\nhalf_angle_deg = 5\n[flow]\nmach = 2\n").find("did you mean \"cone\""),
            std::string::npos);
  // The cone models are steady; the panel model takes k > 0 and [motion].
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\nk = 0.1\n[method]\nmodel = \"cone-exact\"\n")
                .find("steady"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\nk = 0.1\n"), "");
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\nk = -1\n").find("[0, 50]"), std::string::npos);
  EXPECT_NE(
      ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[motion]\nrigid = [\"twist\"]\n").find("job.toml:6:"),
      std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[motion]\nrigid = []\n").find("no motion"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[motion]\nmodes = [{name = \"b\", file = \"nope.csv\"}]\n")
                .find("not found"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[motion]\nrate_normalization = \"qL\"\n").find("qL/2V"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[method]\nharmonic_max_level = 9\n").find("[0, 8]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[method]\nmodel = \"x\"\n").find("unknown model"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = {start = 2, stop = 3}\n").find("step"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = = 5\n").find("job.toml:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = \"ten\"\n[flow]\nmach = 2\n").find("number"), std::string::npos);
}

TEST(Job, BodyKindsAndTheirKeys) {
  const Job j = ParseJobText(
      "[body]\nkind = \"bent-nose\"\nnose_length = 7\ndiameter = 1.75\ncylinder_length = 33.25\n"
      "nose_deflection_deg = 2\naxial_panels = 60\ncircumferential_panels = 24\nbase = \"open\"\n",
      "j.toml", JobPurpose::kGeometry);
  EXPECT_EQ(j.body.kind, "bent-nose");
  EXPECT_DOUBLE_EQ(j.body.nose_deflection_deg, 2.0);
  EXPECT_EQ(j.body.axial_panels, 60);
  EXPECT_FALSE(j.body.closed_base);
  // A key of another kind, a missing required key, and an engine-level geometric error: each at
  // its line.
  EXPECT_NE(ErrorOf("[body]\nkind = \"cone\"\nhalf_angle_deg = 5\nnose_length = 2\n[flow]\nmach = 2\n")
                .find("job.toml:4:"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nkind = \"ogive-cylinder\"\ndiameter = 1\n[flow]\nmach = 2\n").find("nose_length"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nkind = \"frustum\"\nhalf_angle_deg = 5\nnose_radius_ratio = 1.5\n[flow]\nmach = 2\n")
                .find("job.toml:4:"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nkind = \"cone\"\nhalf_angle_deg = 5\naxial_panels = 0\n").find("job.toml:4:"),
            std::string::npos);
}

TEST(Job, ConeModelsNeedAConeAndGeometryJobsNeedNoFlow) {
  const std::string ogive = "[body]\nkind = \"ogive-cylinder\"\nnose_length = 3\ndiameter = 1\n";
  EXPECT_NO_THROW(ParseJobText(ogive, "g.toml", JobPurpose::kGeometry));
  EXPECT_NE(ErrorOf(ogive + "[flow]\nmach = 2\n[method]\nmodel = \"cone-exact\"\n").find("needs [body] kind = \"cone\""),
            std::string::npos);
  EXPECT_NO_THROW(ParseJobText(ogive + "[flow]\nmach = 2\n", "r.toml"));  // the default model is "linear"
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n").find("[flow]"), std::string::npos);  // run needs flow
}

TEST(Job, NonFiniteValuesAreRejectedAtTheirLine) {
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = nan\n[flow]\nmach = 2\n").find("job.toml:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = [2, inf]\n").find("finite"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nkind = \"bent-nose\"\nnose_length = 3\ndiameter = 1\nnose_deflection_deg = -inf\n")
                .find("job.toml:5:"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[reference]\nmoment_center = [0, nan, 0]\n")
                .find("job.toml:6:"), std::string::npos);
}

TEST(Job, BodySweepGivesEveryCombination) {
  const Job j = ParseJobText("[body]\nkind = \"bent-nose\"\nnose_length = 3\ndiameter = 1\ncylinder_length = [2, 4]\n"
                             "nose_deflection_deg = {start = 0, stop = 4, count = 3}\n[flow]\nmach = 2\n",
                             "s.toml");
  const auto v = BodyVariants(j);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[5].spec.cylinder_length, 4);
  EXPECT_EQ(v[5].spec.nose_deflection_deg, 4);
  EXPECT_EQ(v[1].values, (std::vector<std::pair<std::string, double>>{{"cylinder_length", 2}, {"nose_deflection_deg", 2}}));
  EXPECT_EQ(j.body.cylinder_length, 2);  // the first body
  // Every body is validated, and the error names the key's line and the failing value.
  const std::string e = ErrorOf("[body]\nkind = \"ogive-cylinder\"\nnose_length = 3\ndiameter = 1\n"
                                "cylinder_length = [2, -4]\n[flow]\nmach = 2\n");
  EXPECT_NE(e.find("job.toml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("cylinder_length = -4"), std::string::npos) << e;
}

TEST(Job, UnifiedModelKeys) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 8\n[method]\nmodel = \"unified\"\n";
  const Job j = ParseJobText(head + "equivalent_mach = 3.5\nk_mapping = \"physical\"\nrotationality = false\n"
                                    "min_cone_angle_deg = 1\n",
                             "job.toml");
  EXPECT_EQ(j.method.model, "unified");
  EXPECT_EQ(j.method.equivalent_mach, "value");
  EXPECT_EQ(j.method.equivalent_mach_value, 3.5);
  EXPECT_EQ(j.method.k_mapping, "physical");
  EXPECT_FALSE(j.method.rotationality);
  EXPECT_EQ(j.method.min_cone_angle_deg, 1.0);
  EXPECT_EQ(ParseJobText(head + "equivalent_mach = \"surface\"\n", "job.toml").method.equivalent_mach, "surface");
  const Job d = ParseJobText(head, "job.toml");
  EXPECT_EQ(d.method.equivalent_mach, "local");
  EXPECT_EQ(ParseJobText(head + "equivalent_mach = \"shock\"\n", "job.toml").method.equivalent_mach, "shock");
  EXPECT_EQ(d.method.k_mapping, "equivalent");
  EXPECT_TRUE(d.method.rotationality);
  EXPECT_NE(ErrorOf(head + "equivalent_mach = 0.9\n").find("job.toml:7"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "equivalent_mach = \"aft\"\n").find("\"shock\", \"surface\""), std::string::npos);
  EXPECT_NE(ErrorOf(head + "k_mapping = \"x\"\n").find("unknown k_mapping"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "rotationality = 1\n").find("true or false"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "min_cone_angle_deg = 50\n").find("[0, 45)"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 2\n[method]\nmodel = \"linear\"\nk_mapping = \"physical\"\n")
                .find("unified\" only"),
            std::string::npos);
}

// No [method] keys: the unified model, its options left to hypan ("auto", resolved per body and
// Mach number, engine/hypersonic/method_defaults.h), exact tangency.
TEST(Job, DefaultsNeedNoMethodKeys) {
  const Job j = ParseJobText("[body]\nhalf_angle_deg = 5\n[flow]\nmach = 8\n", "job.toml");
  EXPECT_EQ(j.method.model, "unified");
  EXPECT_EQ(j.method.steady_euler, "auto");
  EXPECT_EQ(j.method.influence_mach, "auto");
  EXPECT_EQ(j.method.compressibility_axis, "auto");
  EXPECT_EQ(j.method.boundary_condition, "tangency");
  EXPECT_EQ(j.method.blunt_faces, "modified-newtonian");
  EXPECT_EQ(j.method.spherical_cap, "newtonian");
}

TEST(Job, SphericalCapKey) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 3\n[method]\n";
  for (const char* v : {"newtonian", "unified"})
    EXPECT_EQ(ParseJobText(head + "spherical_cap = \"" + v + "\"\n", "job.toml").method.spherical_cap, v);
  const std::string e = ErrorOf(head + "spherical_cap = \"sphere\"\n");
  EXPECT_NE(e.find("job.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("spherical_cap"), std::string::npos) << e;
}

// The flight condition: one value per key, one of reynolds_number / altitude_m, errors at the key.
TEST(Job, FlightConditionKeys) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 3\n";
  EXPECT_FALSE(ParseJobText(head, "job.toml").flow.flight.Viscous());
  const Job j =
      ParseJobText(head + "reynolds_number = 2e7\nwall_temperature_ratio = 0.5\ntransition = 5e5\n", "job.toml");
  EXPECT_TRUE(j.flow.flight.Viscous());
  EXPECT_EQ(*j.flow.flight.reynolds_number, 2e7);
  EXPECT_EQ(j.flow.flight.wall_temperature_ratio, 0.5);
  EXPECT_EQ(j.flow.flight.transition, "reynolds");
  EXPECT_EQ(j.flow.flight.transition_reynolds, 5e5);
  const Job a =
      ParseJobText(head + "altitude_m = 20000\nreference_length_m = 2.5\ntransition = \"laminar\"\n", "job.toml");
  EXPECT_EQ(*a.flow.flight.altitude_m, 20000);
  EXPECT_EQ(a.flow.flight.transition, "laminar");
  struct Bad {
    std::string text, line, word;
  };
  // A sweep of the Reynolds number (or altitude): one variant per value, after the body's.
  const Job sw = ParseJobText(head + "reynolds_number = [1e6, 1e7]\n", "job.toml");
  ASSERT_EQ(sw.flight_sweep.size(), 1u);
  const std::vector<BodyVariant> v = BodyVariants(sw);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(*v[1].flight.reynolds_number, 1e7);
  EXPECT_EQ(v[1].values, (std::vector<std::pair<std::string, double>>{{"reynolds_number", 1e7}}));
  EXPECT_EQ(SweptColumn("reynolds_number"), "flight_reynolds_number");
  EXPECT_EQ(SweptColumn("diameter"), "body_diameter");
  for (const Bad& b :
       {Bad{"reynolds_number = 1e7\nwall_temperature_ratio = [0.5, 1]\n", "job.toml:6", "one value"},
        Bad{"reynolds_number = [1e7, -1]\n", "job.toml:5", "1e3"},
        Bad{"reynolds_number = 10\n", "job.toml:5", "thin layer"},
        Bad{"reynolds_number = -3\n", "job.toml:5", "reynolds_number"},
        Bad{"altitude_m = 1000\n", "job.toml:5", "reference_length_m"},
        Bad{"altitude_m = 90000\nreference_length_m = 1\n", "job.toml:5", "86000"},
        Bad{"reynolds_number = 1e7\naltitude_m = 10\n", "job.toml:6", "not both"},
        Bad{"wall_temperature_ratio = 0.5\n", "job.toml:5", "flight condition"},
        Bad{"reynolds_number = 1e7\ntransition = \"sometimes\"\n", "job.toml:6", "transition"},
        Bad{"altitude_m = 1000\nreference_length_m = 1\ntemperature_k = 300\n", "job.toml:7", "standard atmosphere"}}) {
    const std::string e = ErrorOf(head + b.text);
    EXPECT_NE(e.find(b.line), std::string::npos) << b.text << " -> " << e;
    EXPECT_NE(e.find(b.word), std::string::npos) << b.text << " -> " << e;
  }
  EXPECT_NE(ErrorOf(head + "reynolds_number = 1e7\n[method]\nmodel = \"cone-exact\"\n").find("inviscid"),
            std::string::npos);
  // A trajectory: [[case]] tables with their own altitude, one variant per value with its cases.
  const std::string body = "[body]\nhalf_angle_deg = 5\n[flow]\nreference_length_m = 1\n";
  const Job t = ParseJobText(body +
                                 "[[case]]\nmach = 2\naltitude_m = 1e4\n[[case]]\nmach = 4\naltitude_m = 2e4\n"
                                 "[[case]]\nmach = 4\nalpha_deg = 2\naltitude_m = 2e4\n",
                             "job.toml");
  EXPECT_EQ(t.flow.case_flight_key, "altitude_m");
  const std::vector<BodyVariant> tv = BodyVariants(t);
  ASSERT_EQ(tv.size(), 2u);
  ASSERT_TRUE(tv[1].cases.has_value());
  EXPECT_EQ(tv[1].cases->size(), 2u);
  EXPECT_EQ(*tv[1].flight.altitude_m, 2e4);
  for (const Bad& b :
       {Bad{"[[case]]\nmach = 2\naltitude_m = 1e4\n[[case]]\nmach = 3\n", "job.toml:8", "every [[case]]"},
        Bad{"[[case]]\nmach = 2\n[[case]]\nmach = 3\naltitude_m = 1e4\n", "job.toml:7", "every [[case]]"},
        Bad{"[[case]]\nmach = 2\naltitude_m = 1e4\nreynolds_number = 1e7\n", "job.toml:5", "not both"},
        Bad{"[[case]]\nmach = 2\nreynolds_number = 10\n", "job.toml:7", "thin layer"}}) {
    const std::string e = ErrorOf(body + b.text);
    EXPECT_NE(e.find(b.line), std::string::npos) << b.text << " -> " << e;
    EXPECT_NE(e.find(b.word), std::string::npos) << b.text << " -> " << e;
  }
  EXPECT_NE(
      ErrorOf("[body]\nhalf_angle_deg = 5\n[flow]\n[[case]]\nmach = 2\naltitude_m = 1e4\n").find("reference_length_m"),
      std::string::npos);
}

TEST(Job, BoundaryConditionKey) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 3\n[method]\n";
  for (const char* v : {"tangency", "mass-flux", "radial"})
    EXPECT_EQ(ParseJobText(head + "boundary_condition = \"" + v + "\"\n", "job.toml").method.boundary_condition, v);
  EXPECT_NE(ErrorOf(head + "boundary_condition = \"neumann\"\n").find("job.toml:6"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "boundary_condition = \"mass-flux\"\n[motion]\nrigid = [\"pitch\"]\n").find("steady only"),
            std::string::npos);
}

TEST(Job, CompressibilityAxisKey) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 3\n[method]\n";
  EXPECT_EQ(ParseJobText(head, "job.toml").method.compressibility_axis, "auto");
  for (const char* v : {"auto", "body", "nose", "wind"})
    EXPECT_EQ(ParseJobText(head + "compressibility_axis = \"" + v + "\"\n", "job.toml").method.compressibility_axis, v);
  const Job j = ParseJobText(head + "compressibility_axis = [1, 0, -0.05]\n", "job.toml");
  EXPECT_EQ(j.method.compressibility_axis, "vector");
  EXPECT_EQ(j.method.compressibility_direction[2], -0.05);
  EXPECT_NE(ErrorOf(head + "compressibility_axis = \"stability\"\n").find("job.toml:6"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "compressibility_axis = [-1, 0, 0]\n").find("downstream"), std::string::npos);
  EXPECT_NE(ErrorOf("[body]\nhalf_angle_deg = 5\nsymmetry = \"half\"\n[flow]\nmach = 3\n[method]\n"
                    "compressibility_axis = [1, 0.1, 0]\n")
                .find("plane y = 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "compressibility_axis = \"wind\"\n[motion]\nrigid = [\"pitch\"]\n").find("steady only"),
            std::string::npos);
}

TEST(Job, SteadyEulerKey) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 6\n[method]\n";
  EXPECT_EQ(ParseJobText(head + "model = \"unified\"\n", "job.toml").method.steady_euler, "auto");
  EXPECT_EQ(ParseJobText(head + "model = \"unified\"\nsteady_euler = \"cone\"\n", "job.toml").method.steady_euler, "cone");
  EXPECT_EQ(ParseJobText(head + "model = \"unified\"\nsteady_euler = \"shock-expansion\"\n", "job.toml").method.steady_euler,
            "shock-expansion");
  EXPECT_NE(ErrorOf(head + "model = \"unified\"\nsteady_euler = \"newtonian\"\n").find("job.toml:7"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "model = \"linear\"\nsteady_euler = \"cone\"\n").find("unified"), std::string::npos);
}

TEST(Job, InfluenceMachKey) {
  const std::string head = "[body]\nhalf_angle_deg = 5\n[flow]\nmach = 3\n[method]\nmodel = \"unified\"\n";
  EXPECT_EQ(ParseJobText(head, "job.toml").method.influence_mach, "auto");
  EXPECT_EQ(ParseJobText(head + "influence_mach = \"receiver\"\n", "job.toml").method.influence_mach, "receiver");
  EXPECT_NE(ErrorOf(head + "influence_mach = \"pair\"\n").find("job.toml:7"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "influence_mach = \"receiver\"\nequivalent_mach = \"shock\"\n").find("local"),
            std::string::npos);
  // Harmonic too (the harmonic kernel takes receiver Mach numbers where no source is superinclined).
  EXPECT_EQ(ParseJobText(head + "influence_mach = \"receiver\"\n[motion]\nrigid = [\"pitch\"]\n", "job.toml")
                .method.influence_mach,
            "receiver");
}

TEST(Job, MissingFileIsAJobError) { EXPECT_THROW(ParseJobFile("/nonexistent/job.toml"), JobError); }

}  // namespace
}  // namespace hypan::batch
