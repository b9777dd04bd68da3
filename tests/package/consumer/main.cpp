// Uses the installed package: the version, exact cone theory, a job run from its text, and the
// engine's analysis API on the same body (the same CN_alpha).
#include <cstdio>
#include <numbers>

#include <hypan/hypan.h>

int main() {
  hypan::engine::ConeQuery q;
  q.mach = 6;
  q.half_angle = 10 * std::numbers::pi / 180;
  const hypan::engine::ConeReport cone = hypan::engine::SolveConeTheory(q);
  const hypan::batch::Job job = hypan::batch::ParseJobText(
      "[body]\nkind = \"cone\"\nhalf_angle_deg = 10\naxial_panels = 12\ncircumferential_panels = 16\n"
      "symmetry = \"half\"\n[flow]\nmach = 6\nalpha_deg = 2\n",
      "consumer.toml");
  const hypan::batch::RunResult r = hypan::batch::RunJobCases(job);
  const auto analysis = hypan::batch::MakeJobAnalysis(job);
  const hypan::engine::MachPoint point = analysis->analysis->At(6.0);
  std::printf("hypan %s cone CN_alpha %.6f panels CN_alpha %.6f analysis CN_alpha %.6f\n", hypan::version(),
              cone.statics.cn_alpha, r.derivatives.at(0).CN_alpha, point.CN_alpha());
  return r.derivatives.at(0).status == "ok" && point.CN_alpha() == r.derivatives.at(0).CN_alpha ? 0 : 1;
}
