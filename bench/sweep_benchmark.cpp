// Sweep throughput end to end, as `hypan run --out` does it: a job of 2 Mach numbers × 3 k ×
// 3 α on a 512-panel ogive-cylinder with pitch and plunge, through the scheduler (units per
// (body, Mach), every k on one steady model), HDF5 part files and the merged result file.
// Counter cases_per_s; bench/compare guards it as a ratio to BM_Calibration.
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include "hypan/batch/job.h"
#include "hypan/batch/sweep.h"

namespace {

constexpr const char* kSweepJob = R"(
[body]
kind = "ogive-cylinder"
nose_length = 3
diameter = 1
cylinder_length = 5
axial_panels = 32
circumferential_panels = 16
[flow]
mach = [2, 4]
alpha_deg = [0, 2, 4]
k = [0, 0.1, 0.3]
[reference]
moment_center = [4, 0, 0]
[motion]
rigid = ["pitch", "plunge"]
)";

void BM_SweepThroughput(benchmark::State& state) {
  namespace fs = std::filesystem;
  const hypan::batch::Job job = hypan::batch::ParseJobText(kSweepJob, "sweep-benchmark.toml");
  const fs::path dir = fs::temp_directory_path() / fmt::format("hypan-sweep-bench-{}", getpid());
  fs::create_directories(dir);
  std::size_t cases = 0;
  for (auto _ : state) {
    hypan::batch::SweepOptions o;
    o.out = (dir / "r.h5").string();
    const hypan::batch::SweepOutcome out = hypan::batch::RunSweep(job, o);
    cases += out.result.cases.size();
    state.PauseTiming();
    fs::remove_all(dir / "r.h5");
    fs::remove_all(dir / "r.h5.parts");
    state.ResumeTiming();
  }
  fs::remove_all(dir);
  state.counters["cases_per_s"] = benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepThroughput)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
