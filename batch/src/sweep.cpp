#include "hypan/batch/sweep.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "hypan/batch/cone_cases.h"
#include "hypan/batch/damaged_file_probe.h"
#include "hypan/batch/finned_body_cases.h"
#include "hypan/batch/hdf5_results.h"
#include "hypan/batch/job_runner.h"
#include "hypan/batch/mesh_output.h"
#include "hypan/batch/panel_cases.h"
#include "hypan/batch/surface_cases.h"
#include "hypan/engine/geometry/bodies.h"
#include "hypan/version.h"

namespace hypan::batch {
namespace fs = std::filesystem;
namespace {

std::string Now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Group {
  std::size_t body;
  double mach, k;
};

// Below this many panels one group leaves the threads idle much of the time (a 1,000-panel
// steady group takes ~70 ms on 2 threads, mostly in serial phases), so groups run side by side.
constexpr std::size_t kConcurrentGroupMaxPanels = 1500;

// Groups of one body and Mach number are computed together: one mesh, steady model and unified
// set-up serve every k. A cone model's group is its own unit (nothing there is shared).
std::vector<std::vector<std::size_t>> ComputeUnits(const Job& job, const std::vector<Group>& groups,
                                                   const std::vector<std::size_t>& pending) {
  std::vector<std::vector<std::size_t>> units;
  std::map<std::pair<std::size_t, double>, std::size_t> unit_of;
  for (std::size_t i : pending) {
    if (!HasBodyPanels(job)) {
      units.push_back({i});
      continue;
    }
    const auto [at, fresh] = unit_of.try_emplace({groups[i].body, groups[i].mach}, units.size());
    if (fresh) units.emplace_back();
    units[at->second].push_back(i);
  }
  return units;
}

// Runs the groups of one unit (same body and Mach number), handing each group's result to
// `checkpoint(position in the unit, result)` as soon as its k is done.
void RunUnit(const Job& job, const BodyVariant& body, const std::vector<Group>& unit,
             const std::function<void(const std::string&)>& log,
             const std::function<void(std::size_t, GroupResult&&)>& checkpoint) {
  Job one = JobForBody(job, body);
  one.flow.mach = {unit.front().mach};
  one.flow.k.clear();
  for (const Group& g : unit) one.flow.k.push_back(g.k);
  std::vector<bool> done(unit.size(), false);
  auto group_done = [&](RunResult&& r) {
    FailNonFinite(r);
    TagBody(r, body);
    const double k = r.derivatives.empty() ? r.cases.front().k : r.derivatives.front().k;
    std::size_t u = 0;
    while (u < unit.size() && unit[u].k != k) ++u;
    if (u == unit.size() || done[u]) throw std::logic_error(fmt::format("rows at k = {} fit no group of the unit", k));
    done[u] = true;
    GroupResult g{std::move(r.cases), std::move(r.derivatives), {}, {}, {}};
    for (auto& f : r.cp_fields) g.cp.push_back(std::move(f.cp));
    g.cp_motions = std::move(r.motion_cp);
    checkpoint(u, std::move(g));
  };
  if (!HasBodyPanels(job)) {
    group_done(RunWithoutBodyPanels(one));  // one group per unit
  } else {
    PanelRunOptions o;
    o.keep_cp = job.output.store_cp;
    o.log = log;
    o.on_k_done = group_done;
    std::optional<RunResult> fins;  // fins on the body: solved apart, added to each k's rows
    std::optional<engine::LoadReference> ref;
    std::optional<FinsOnBody> on_body;
    if (!one.surfaces.empty()) {
      const engine::SurfaceMesh mesh = engine::MakeBodySurface(one.body).mesh;
      ref = PanelReference(one, &mesh);
      on_body = FinsOf(one, mesh, *ref);
      fins = RunSurfaceJob(on_body->job, on_body->tables);
      o.on_k_done = [&](RunResult&& r) {
        const double k = r.derivatives.empty() ? r.cases.front().k : r.derivatives.front().k;
        AddFins(r, RowsAtK(*fins, k), *on_body, *ref);
        group_done(std::move(r));
      };
    }
    RunPanelJob(BodyAlone(one), o);
  }
  for (std::size_t u = 0; u < unit.size(); ++u)
    if (!done[u])
      throw std::logic_error(fmt::format("the run of M {} gave no rows at k = {}", unit[u].mach, unit[u].k));
}

// Why a part file read back for group g cannot be merged ("" when it can): every case of the group
// in order, at the group's Mach number and k, one derivatives row, and (panel models keeping Cp)
// one Cp row per case.
std::string PartProblem(const GroupResult& part, const Job& job, const Group& g, const BodyVariant& body,
                        const std::string& digest) {
  if (part.job_digest != digest)
    return part.job_digest.empty() ? "it carries no job digest"
                                   : "another job, or another version of hypan, wrote it (its job digest differs)";
  const std::vector<std::pair<double, double>> angles = job.flow.AnglesOf(g.mach, g.k);
  if (part.cases.size() != angles.size())
    return fmt::format("{} cases where the group has {}", part.cases.size(), angles.size());
  for (std::size_t c = 0; c < angles.size(); ++c) {
    const CaseResult& r = part.cases[c];
    if (r.mach != g.mach || r.k != g.k || r.alpha_deg != angles[c].first || r.beta_deg != angles[c].second ||
        r.body != body.values)
      return fmt::format("case {} is (M {}, k {}, alpha {}, beta {}), not the group's", c, r.mach, r.k, r.alpha_deg,
                         r.beta_deg);
  }
  if (part.derivatives.size() != 1 || part.derivatives[0].mach != g.mach || part.derivatives[0].k != g.k)
    return fmt::format("{} derivatives rows where the group has 1", part.derivatives.size());
  if (HasBodyPanels(job) && job.output.store_cp && part.cp.size() != angles.size())
    return fmt::format("{} Cp rows for {} cases", part.cp.size(), angles.size());
  return "";
}

// Units run side by side (one thread each) when each is too small to use the threads well:
// a single process (MPI members claim from a shared counter on the main thread only), several
// units, and a panel model on few panels or a cone model.
bool ConcurrentGroups(const Job& job, const std::vector<engine::BodySurface>& surfaces, const SweepTeam& team,
                      std::size_t pending) {
  if (team.size > 1 || pending < 2 || omp_get_max_threads() < 2) return false;
  if (!HasBodyPanels(job)) return true;
  std::size_t panels = 0;
  for (const auto& s : surfaces) panels = std::max(panels, s.mesh.triangles.size());
  return panels <= kConcurrentGroupMaxPanels;
}

// Before any work: FILE.h5 may be created, or replaced when it is a result file of hypan; with
// --resume an existing one must hold the same job text. Anything else is left untouched.
void CheckResultTarget(const Job& job, const SweepOptions& opt) {
  CheckOutputPath(opt.out, "--out");
  const fs::path parts = PartsFolder(opt.out);
  std::error_code ec;
  if (fs::exists(parts, ec) && !fs::is_directory(parts, ec))
    throw JobError(fmt::format("--out {}: {} exists and is not a folder", opt.out, parts.string()));
  if (!fs::exists(opt.out, ec)) return;
  if (opt.team.size == 1) ProbeDamagedFile(opt.out, [&] { ResultFileJobText(opt.out); });  // no fork under MPI
  const std::optional<std::string> text = ResultFileJobText(opt.out);
  if (!text)
    throw JobError(fmt::format("--out {}: exists and is not a result file of hypan; refusing to overwrite it",
                               opt.out));
  if (opt.resume && *text != job.text)
    throw JobError(fmt::format("--out {}: was written for a different job text; --resume needs the same job file",
                               opt.out));
}

// Holds FILE.h5.lock (flock) for the run, so that two runs never interleave their parts: a whole
// run exclusively, job-array slices shared (they write disjoint parts). The kernel drops the lock
// when the process dies, so a killed run never blocks the next one.
class OutputLock {
 public:
  OutputLock(const std::string& out, bool shared) : path_(out + ".lock"), exclusive_(!shared) {
    for (;;) {
      fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0) throw JobError(fmt::format("--out {}: cannot create the lock file {}", out, path_));
      if (flock(fd_, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
        std::string holder = ReadText(path_);
        holder.erase(holder.find_last_not_of(" \n") + 1);
        close(fd_);
        throw JobError(fmt::format("--out {}: another hypan run (PID {}) is writing it (lock {})", out,
                                   holder.empty() ? "unknown" : holder, path_));
      }
      // The previous holder may have removed the file after we opened it: lock the one in place.
      struct stat a {}, b {};
      if (fstat(fd_, &a) == 0 && stat(path_.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) break;
      close(fd_);
    }
    // The PID is only for the message of a second run: failing to write it is harmless.
    const std::string pid = fmt::format("{}\n", static_cast<long>(getpid()));
    [[maybe_unused]] const bool noted = ftruncate(fd_, 0) == 0 && pwrite(fd_, pid.data(), pid.size(), 0) >= 0;
  }
  ~OutputLock() {
    if (exclusive_) unlink(path_.c_str());  // slices leave it: another may still hold it
    close(fd_);
  }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
  bool exclusive_;
  int fd_ = -1;
};

// Removes the temporaries (NAME.tmp-PID, NAME.tmp.PID) that writers killed mid-write left in
// `folder`; `name` limits them to one file's. A temporary of a live process is kept.
void RemoveStaleTemporaries(const fs::path& folder, const std::string& name) {
  static const std::regex tmp(R"((.*)\.tmp[-.]([0-9]{1,9}))");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (!std::regex_match(file, m, tmp) || (!name.empty() && m[1] != name)) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(m[2]));
    if (pid == getpid() || kill(pid, 0) == 0 || errno != ESRCH) continue;
    fs::remove(e.path(), ec);
  }
}

// The "auto" [method] options as resolved per (mach, k) row, with their reasons: a JSON list of
// {mach, k, key, value, reason} for /meta.
std::string MethodChoicesJson(const std::vector<DerivativeRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const DerivativeRow& d : rows)
    for (const auto& c : d.choices)
      out.push_back({{"mach", d.mach}, {"k", d.k}, {"key", c.key}, {"value", c.value}, {"reason", c.reason}});
  return out.dump();
}

}  // namespace

std::string PartsFolder(const std::string& out) { return out + ".parts"; }

SweepOutcome RunSweep(const Job& job, const SweepOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const std::string started = Now();
  const SweepTeam& team = opt.team;
  auto barrier = [&] {
    if (team.barrier) team.barrier();
  };
  long long local_claims = 0;
  auto claim = [&] { return team.claim ? team.claim() : local_claims++; };
  if (opt.shards < 1 || opt.shard < 0 || opt.shard >= opt.shards)
    throw JobError(fmt::format("--shard {}/{}: need 0 <= i < n", opt.shard, opt.shards));
  CheckResultTarget(job, opt);
  std::optional<OutputLock> lock;
  if (team.rank == 0) lock.emplace(opt.out, opt.shards > 1);
  if (team.rank == 0 && opt.shards == 1) {  // alone on the file: any temporary left is a dead writer's
    const fs::path out(opt.out);
    RemoveStaleTemporaries(out.parent_path().empty() ? fs::path(".") : out.parent_path(), out.filename().string());
    RemoveStaleTemporaries(PartsFolder(opt.out), "");
  }
  const std::vector<BodyVariant> bodies = BodyVariants(job);
  std::vector<Group> groups;
  std::vector<Job> variant_jobs;  // each body and flight condition's own job (its [[case]] tables)
  for (const BodyVariant& b : bodies) variant_jobs.push_back(JobForBody(job, b));
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (double m : variant_jobs[b].flow.mach)
      for (double k : variant_jobs[b].flow.k)
        if (!variant_jobs[b].flow.AnglesOf(m, k).empty()) groups.push_back({b, m, k});
  auto mine = [&](std::size_t g) { return static_cast<int>(g % static_cast<std::size_t>(opt.shards)) == opt.shard; };
  auto part_of = [&](std::size_t g) { return PartsFolder(opt.out) + fmt::format("/group_{:04d}.h5", g); };

  // Every member checks the folder as it was before anyone touched it; then one creates it.
  const fs::path parts = PartsFolder(opt.out);
  const fs::path job_copy = parts / "job.toml";
  const std::string digest = JobDigest(job.text);
  barrier();
  // A folder without its job.toml holds no work (its creation was cut short, e.g. by a full
  // disk): it is used as if new. With parts in it but no job to check them against, it is refused.
  const bool existed = fs::exists(job_copy);
  barrier();
  if (!existed && fs::exists(parts)) {
    for (const auto& e : fs::directory_iterator(parts))
      if (e.path().extension() == ".h5")
        throw JobError(fmt::format("{}: {} holds parts but no job.toml, so they cannot be checked against "
                                   "the job: delete the folder",
                                   opt.out, parts.string()));
    if (team.rank == 0 && opt.log) opt.log(fmt::format("{} has no job.toml (an unfinished start): reusing it", parts.string()));
  }
  if (existed) {
    if (!opt.resume && opt.shards == 1)
      throw JobError(fmt::format("{}: an interrupted run left {}; continue it with --resume, or delete the folder",
                                 opt.out, parts.string()));
    if (ReadText(job_copy) != job.text)
      throw JobError(fmt::format("{}: {} belongs to a different job text; --resume needs the same job file",
                                 opt.out, parts.string()));
  } else if (team.rank == 0) {
    fs::create_directories(parts);
    WriteFileAtomically(job_copy.string(), job.text);  // a concurrent slice sees all of it or nothing
  }
  barrier();

  // Geometry and hinge for the merged file (panel models).
  std::vector<engine::BodySurface> surfaces;
  if (HasBodyPanels(job))
    for (const auto& b : bodies) {
      surfaces.push_back(engine::MakeBodySurface(b.spec));
      // Fins that cannot stand on this body are an input error before any work.
      if (!job.surfaces.empty()) {
        const Job one = JobForBody(job, b);
        FinsOf(one, surfaces.back().mesh, PanelReference(one, &surfaces.back().mesh));
      }
    }
  const bool has_hinge = HasBodyPanels(job) && job.body.kind == "bent-nose";

  SweepOutcome outcome;
  outcome.groups_total = groups.size();
  for (const auto& s : surfaces) AddWarnings(outcome.result, s.warnings);
  std::vector<GroupResult> done(groups.size());
  std::vector<bool> have(groups.size(), false);
  std::vector<std::size_t> pending;
  // Reads part i into done[i]; the reason it cannot be used, or "" (damaged, foreign or short).
  auto read_part = [&](std::size_t i) -> std::string {
    try {
      if (team.size == 1) ProbeDamagedFile(part_of(i), [&] { ReadGroupPart(part_of(i)); });  // no fork under MPI
      done[i] = ReadGroupPart(part_of(i));
      return PartProblem(done[i], variant_jobs[groups[i].body], groups[i], bodies[groups[i].body], digest);
    } catch (const std::exception& e) {
      return e.what();
    }
  };
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (!mine(i)) continue;
    if (fs::exists(part_of(i))) {
      // A part is merged only when it reads back whole and matches its group; a corrupt or
      // foreign one is said, removed and recomputed (never found only at the merge).
      const std::string problem = read_part(i);
      if (problem.empty()) {
        have[i] = true;
        ++outcome.groups_resumed;
        continue;
      }
      if (opt.log) opt.log(fmt::format("part {} cannot be used ({}): computing it again", part_of(i), problem));
      done[i] = {};
      std::error_code ec;
      fs::remove(part_of(i), ec);
    }
    pending.push_back(i);
  }
  barrier();  // every member has the same pending list before any part is written
  if (outcome.groups_resumed && opt.log)
    opt.log(fmt::format("resuming: {} of {} groups already done", outcome.groups_resumed, groups.size()));

  SweepProgress prog;
  prog.groups_total = pending.size();
  for (std::size_t i : pending)
    prog.cases_total += variant_jobs[groups[i].body].flow.AnglesOf(groups[i].mach, groups[i].k).size();
  bool stopped = false;
  // Checkpoints a finished group and reports progress (one thread at a time).
  auto finish = [&](std::size_t i, GroupResult&& g) {
    done[i] = std::move(g);
    done[i].job_digest = digest;
    WriteGroupPart(part_of(i), done[i], has_hinge);
    have[i] = true;
    ++outcome.groups_run;
    // With several members a shared counter of finished groups is the global measure.
    prog.groups_done = team.finish ? static_cast<std::size_t>(team.finish()) : prog.groups_done + 1;
    // Cases per group can differ (explicit case lists): scale by the mean.
    prog.cases_done = prog.groups_total ? prog.cases_total * prog.groups_done / prog.groups_total : 0;
    prog.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    prog.cases_per_s = prog.cases_done / std::max(prog.elapsed_s, 1e-9);
    prog.eta_s = (prog.cases_total - prog.cases_done) / std::max(prog.cases_per_s, 1e-9);
    if (opt.progress && team.rank == 0) opt.progress(prog);
  };
  const std::vector<std::vector<std::size_t>> units = ComputeUnits(job, groups, pending);
  // Runs unit u and checkpoints each of its groups (finish: one thread at a time).
  // A stop request ends a unit after the group just checkpointed, as it ends the sweep between units.
  struct Stopped {};
  auto run_unit = [&](std::size_t u, const std::function<void(std::size_t, GroupResult &&)>& checkpoint) {
    std::vector<Group> unit;
    for (std::size_t i : units[u]) unit.push_back(groups[i]);
    try {
      RunUnit(job, bodies[unit.front().body], unit, opt.log, [&](std::size_t e, GroupResult&& g) {
        checkpoint(units[u][e], std::move(g));
        if (opt.stop && opt.stop->load() && e + 1 < unit.size()) throw Stopped{};
      });
    } catch (const Stopped&) {
    }
  };
  if (ConcurrentGroups(job, surfaces, team, units.size())) {
    // Small groups: one per thread, each run single-threaded (OpenMP regions inside do not nest);
    // the HDF5 library is not thread-safe, so checkpoints are written one at a time.
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr failure;
    const int levels = omp_get_max_active_levels();
    omp_set_max_active_levels(1);
#pragma omp parallel
    {
      for (;;) {
        if ((opt.stop && opt.stop->load()) || failed) break;
        const std::size_t c = next++;
        if (c >= units.size()) break;
        try {
          run_unit(c, [&](std::size_t i, GroupResult&& g) {
#pragma omp critical(hypan_sweep_checkpoint)
            finish(i, std::move(g));
          });
        } catch (...) {
#pragma omp critical(hypan_sweep_failure)
          if (!failed.exchange(true)) failure = std::current_exception();
        }
      }
    }
    omp_set_max_active_levels(levels);
    if (failure) std::rethrow_exception(failure);
  } else {
    while (!(opt.stop && opt.stop->load())) {
      const long long c = claim();
      if (c < 0 || static_cast<std::size_t>(c) >= units.size()) break;
      run_unit(static_cast<std::size_t>(c), finish);
    }
  }
  stopped = opt.stop && opt.stop->load();
  barrier();
  outcome.interrupted = team.any ? team.any(stopped) : stopped;
  if (team.rank != 0) return outcome;  // the first member merges

  // Whatever is on disk now: this member's groups in memory, the others' from their parts.
  bool all = true;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (have[i]) continue;
    std::string problem = "missing";
    if (fs::exists(part_of(i))) {  // another member's or slice's part: checked like this member's
      problem = read_part(i);
      if (!problem.empty() && opt.log)
        opt.log(fmt::format("part {} cannot be used ({}): left for a run that computes it again", part_of(i), problem));
    }
    have[i] = problem.empty();
    all = all && have[i];
  }
  if (opt.shards > 1 && !all) {
    std::size_t missing = 0;
    for (bool h : have) missing += !h;
    if (opt.log)
      opt.log(fmt::format("shard {}/{} done; {} groups of other shards still missing, so {} is left to the "
                          "shard that completes the set",
                          opt.shard, opt.shards, missing, opt.out));
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (have[i] && mine(i)) {
        outcome.result.cases.insert(outcome.result.cases.end(), done[i].cases.begin(), done[i].cases.end());
        outcome.result.derivatives.insert(outcome.result.derivatives.end(), done[i].derivatives.begin(),
                                          done[i].derivatives.end());
      }
    return outcome;
  }
  if (!all && !outcome.interrupted) outcome.interrupted = true;  // a member stopped early

  ResultsFile file;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (!have[i]) continue;
    file.groups.push_back(done[i]);
    file.group_body.push_back(groups[i].body);
    auto& r = outcome.result;
    r.cases.insert(r.cases.end(), done[i].cases.begin(), done[i].cases.end());
    r.derivatives.insert(r.derivatives.end(), done[i].derivatives.begin(), done[i].derivatives.end());
  }
  // Reference values as the models resolve them (for a cone model: one trivial case).
  std::array<double, 3> moment_center = job.reference.moment_center;
  if (!HasBodyPanels(job)) {
    Job one = job;
    one.flow.mach = {job.flow.mach.front()};
    one.flow.alpha_deg = {0.0};
    one.flow.beta_deg = {0.0};
    one.flow.k = {job.flow.k.front()};
    const RunResult r = RunWithoutBodyPanels(one);
    outcome.result.reference_area = r.reference_area;
    outcome.result.reference_length = r.reference_length;
  } else {
    const engine::LoadReference ref = PanelReference(job, surfaces.empty() ? nullptr : &surfaces.front().mesh);
    outcome.result.reference_area = ref.area;
    outcome.result.reference_length = ref.length;
    moment_center = {ref.moment_center.x(), ref.moment_center.y(), ref.moment_center.z()};
  }
  for (std::size_t b = 0; b < surfaces.size(); ++b) file.meshes.push_back({&surfaces[b].mesh, bodies[b].values});
  file.has_hinge = has_hinge;
  file.reference_area = outcome.result.reference_area;
  file.reference_length = outcome.result.reference_length;
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  file.meta = {{"hypan_version", kVersion},
               {"git_revision", kGitRevision},
               {"job_path", job.path},
               {"job_text", job.text},
               {"model", job.method.model},
               {"compressibility_axis", job.method.compressibility_axis},
               {"steady_euler", job.method.steady_euler},
               {"influence_mach", job.method.influence_mach},
               {"boundary_condition", job.method.boundary_condition},
               {"blunt_faces", job.method.blunt_faces},
               {"spherical_cap", job.method.spherical_cap},
               {"method_choices", MethodChoicesJson(outcome.result.derivatives)},
               {"start_time", started},
               {"end_time", Now()},
               {"host", host},
               {"complete", outcome.interrupted ? "false" : "true"}};
  file.meta_numbers = {{"threads", static_cast<double>(omp_get_max_threads())},
                       {"ranks", static_cast<double>(team.size)},
                       {"shards", static_cast<double>(opt.shards)},
                       {"groups", static_cast<double>(file.groups.size())},
                       {"groups_total", static_cast<double>(groups.size())},
                       {"moment_center_x", moment_center[0]},
                       {"moment_center_y", moment_center[1]},
                       {"moment_center_z", moment_center[2]}};
  // A fresh run in which every case failed replaces no earlier results: it has none to give.
  const bool any_ok = std::any_of(outcome.result.cases.begin(), outcome.result.cases.end(),
                                  [](const CaseResult& c) { return c.status == "ok"; });
  std::error_code exists_ec;
  if (!any_ok && !opt.resume && fs::exists(opt.out, exists_ec)) {
    outcome.result.warnings.push_back(
        fmt::format("every case failed: {} (an earlier run's results) is left as it was", opt.out));
    if (!outcome.interrupted && opt.shards == 1) fs::remove_all(parts);
    return outcome;
  }
  WriteResultsFile(opt.out, file);
  outcome.wrote_file = true;
  // Slices of a job array may still be reading parts: they keep the folder (same job text,
  // so a later slice or --resume run reuses it).
  if (!outcome.interrupted && opt.shards == 1) fs::remove_all(parts);
  return outcome;
}

}  // namespace hypan::batch
