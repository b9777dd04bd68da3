// The `hypan` Python module's native part (_hypan): the command's cone theory and job runner,
// with the same numbers as `hypan cone --json` and `hypan run --json` (their JSON is the one
// contract; hypan/__init__.py turns it into dicts and pandas DataFrames). The GIL is released
// while hypan computes, so other Python threads run meanwhile.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "hypan/batch/job.h"
#include "hypan/batch/job_runner.h"
#include "hypan/batch/panel_cases.h"
#include "hypan/batch/report.h"
#include "hypan/engine/cone/cone_theory.h"
#include "hypan/engine/core/errors.h"
#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/panel_analysis.h"
#include "hypan/version.h"

namespace py = pybind11;

namespace {

std::string ConeJson(double mach, double half_angle_deg, double gamma, double pivot) {
  if (!std::isfinite(pivot)) throw hypan::engine::InputError("pivot", "pivot must be a finite number");
  hypan::engine::ConeQuery q;
  q.mach = mach;
  q.half_angle = half_angle_deg * std::numbers::pi / 180.0;
  q.gamma = gamma;
  q.pivot_over_length = pivot;
  std::string out;
  {
    py::gil_scoped_release free;
    out = hypan::batch::ConeReportJson(hypan::engine::SolveConeTheory(q)).dump();
  }
  return out;
}

// An (n, 3) array of a panel field stored per axis.
py::array_t<double> Columns3(const std::array<hypan::engine::AlignedDoubles, 3>& f, std::size_t n) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(3)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(i), k) = f[static_cast<std::size_t>(k)][i];
  return a;
}

py::dict Panels(const hypan::engine::Panels& p);

// The job's results as JSON text, and with `panels` the body's panels and every case's Cp.
py::dict RunJob(const std::string& text, const std::string& source, bool panels) {
  using namespace hypan::batch;
  hypan::batch::RunResult r;
  hypan::engine::Panels p;
  const Job job = ParseJobText(text, source);
  if (panels && !HasBodyPanels(job))
    throw JobError(source +
                   ": the cone models and isolated lifting surfaces have no body panels (panels=True needs "
                   "a panel model on a body)");
  if (panels && !job.body_sweep.empty())
    throw JobError(source + ": panels=True gives one body's panels; this job sweeps [body] parameters");
  {
    py::gil_scoped_release free;
    PanelRunOptions o;
    o.keep_cp = panels;
    r = RunJobCases(job, o);
    if (panels) p = hypan::engine::MakePanels(hypan::engine::MakeBodySurface(job.body).mesh);
  }
  py::dict out;
  out["json"] = RunResultJson(r).dump();
  if (panels) {
    out["panels"] = Panels(p);
    py::array_t<double> cp({static_cast<py::ssize_t>(r.cp_fields.size()), static_cast<py::ssize_t>(p.count)});
    auto c = cp.mutable_unchecked<2>();
    py::list names;
    for (std::size_t k = 0; k < r.cp_fields.size(); ++k) {
      names.append(r.cp_fields[k].name);
      for (std::size_t i = 0; i < p.count; ++i) c(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(i)) = r.cp_fields[k].cp[i];
    }
    out["cp"] = cp;
    out["cp_names"] = names;
  }
  return out;
}

// The engine's analysis of a job's body (hypan.Analysis): one steady model per Mach number kept
// for many solves, as scripts and optimisers want. A point holds its analysis alive.
struct PyAnalysis {
  std::shared_ptr<hypan::batch::JobAnalysis> job;
};
struct PyMachPoint {
  std::shared_ptr<hypan::batch::JobAnalysis> job;
  std::shared_ptr<hypan::engine::MachPoint> point;
};

PyAnalysis MakeAnalysis(const std::string& text, const std::string& source) {
  using namespace hypan::batch;
  const Job job = ParseJobText(text, source);
  if (!job.body_sweep.empty())
    throw JobError(source + ": an analysis is of one body; this job sweeps [body] parameters");
  if (!job.flight_sweep.empty() || !job.flow.case_flight_key.empty())
    throw JobError(source + ": an analysis is of one flight condition; this job has several");
  if (!job.surfaces.empty())
    throw JobError(source + ": an analysis is of the body's panels; its [[surface]] fins run with hypan.run");
  py::gil_scoped_release free;
  return {std::shared_ptr<JobAnalysis>(MakeJobAnalysis(job))};
}

PyMachPoint At(const PyAnalysis& a, double mach) {
  if (!(mach > 1 && mach <= hypan::batch::kMaxPanelMach))
    throw hypan::engine::InputError("mach", "mach must be in (1, 50] for the panel models");
  py::gil_scoped_release free;
  return {a.job, std::make_shared<hypan::engine::MachPoint>(a.job->analysis->At(mach))};
}

py::array_t<double> Column(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// Loads and panel arrays of one (α, β) [deg]; the panel fields (velocity, local Mach number,
// source strength, every rule's Cp) with `fields`.
py::dict Solve(const PyMachPoint& p, double alpha_deg, double beta_deg, bool fields) {
  hypan::engine::SteadyCase c;
  {
    py::gil_scoped_release free;
    c = p.point->Solve(alpha_deg * std::numbers::pi / 180, beta_deg * std::numbers::pi / 180, fields);
  }
  const auto& l = c.loads;
  py::dict out;
  for (const auto& [k, v] : {std::pair{"CN", l.CN},
                             {"CA", l.CA},
                             {"CY", l.CY},
                             {"CL", l.CL},
                             {"CD", l.CD},
                             {"Cm", l.Cm},
                             {"Cn", l.Cn},
                             {"Cl", l.Cl}})
    out[k] = v;
  // CA's parts, as in the case rows (docs/viscous.md).
  out["CA_base"] = c.CA_base;
  out["CA_friction"] = c.friction ? c.friction->CA : 0.0;
  out["CA_pressure"] = l.CA - c.CA_base - (c.friction ? c.friction->CA : 0.0);
  out["CN_crossflow"] = c.crossflow ? c.crossflow->CN : 0.0;  // the viscous crossflow's part
  out["Cm_crossflow"] = c.crossflow ? c.crossflow->Cm : 0.0;
  if (c.Ch) out["Ch"] = *c.Ch;
  out["cp"] = Column(c.flow.cp);
  if (c.wall_shear) out["tau_wall"] = Column(c.wall_shear->tau);  // τ_w/q∞ per panel
  out["notes"] = c.notes;
  if (c.fields) {
    const std::size_t n = c.flow.cp.size();
    auto vectors = [n](const std::vector<Eigen::Vector3d>& v) {
      py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(3)});
      auto w = a.mutable_unchecked<2>();
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = v[i][k];
      return a;
    };
    out["velocity"] = vectors(c.fields->velocity);
    out["force"] = vectors(c.fields->force);
    out["mach_local"] = Column(c.fields->local_mach);
    out["source"] = Column(c.fields->source);
    for (std::size_t r = 0; r < c.fields->rule_cp.size(); ++r)
      out[py::str(std::string("cp_") + hypan::engine::kRuleNames[r])] = Column(c.fields->rule_cp[r]);
  }
  return out;
}

// The pitch-and-plunge derivatives at k (k = 0: the k -> 0 limit), rates per q L_ref / V.
py::dict Harmonic(const PyMachPoint& p, double k) {
  std::optional<hypan::engine::PitchPlungeDerivatives> d;
  double k_eval = 0;
  std::string warning;
  {
    py::gil_scoped_release free;
    const hypan::engine::HarmonicPoint h = p.point->Harmonic(k);
    d = h.dynamic();
    k_eval = h.k_eval();
    warning = h.warning();
  }
  if (!d) throw hypan::engine::InputError("motion", "the dynamic derivatives need rigid = [\"pitch\", \"plunge\"]");
  py::dict out;
  out["k_eval"] = k_eval;
  out["CNq_plus_CNalphadot"] = d->CNq_plus_CNalphadot;
  out["Cmq_plus_Cmalphadot"] = d->Cmq_plus_Cmalphadot;
  out["CN_alphadot"] = d->CN_alphadot;
  out["Cm_alphadot"] = d->Cm_alphadot;
  out["CN_q"] = d->CN_q;
  out["Cm_q"] = d->Cm_q;
  out["warning"] = warning;
  return out;
}

py::dict Panels(const hypan::engine::Panels& p) {
  py::dict pd;
  pd["centroid"] = Columns3(p.centroid, p.count);
  pd["normal"] = Columns3(p.normal, p.count);
  py::array_t<double> area(static_cast<py::ssize_t>(p.count));
  py::list component;
  for (std::size_t i = 0; i < p.count; ++i) {
    area.mutable_at(static_cast<py::ssize_t>(i)) = p.area[i];
    component.append(p.component_names.at(static_cast<std::size_t>(p.component[i])));
  }
  pd["area"] = area;
  pd["component"] = component;
  pd["mirror_y"] = p.mirror_y;
  return pd;
}

}  // namespace

PYBIND11_MODULE(_hypan, m) {
  m.doc() = "hypan's native part; use the hypan package (import hypan)";
  m.attr("__version__") = hypan::kVersion;
  m.attr("__git_revision__") = hypan::kGitRevision;
  m.def("cone_json", &ConeJson, py::arg("mach"), py::arg("half_angle_deg"), py::arg("gamma"), py::arg("pivot"));
  m.def("run_job", &RunJob, py::arg("text"), py::arg("source"), py::arg("panels"));
  py::class_<PyAnalysis>(m, "Analysis")
      .def(py::init(&MakeAnalysis), py::arg("text"), py::arg("source"))
      .def("at", &At, py::arg("mach"))
      .def_property_readonly("panels", [](const PyAnalysis& a) { return Panels(a.job->panels); })
      .def_property_readonly("reference", [](const PyAnalysis& a) {
        const auto& r = a.job->reference;
        py::dict d;
        d["area"] = r.area;
        d["length"] = r.length;
        d["moment_center"] = py::make_tuple(r.moment_center.x(), r.moment_center.y(), r.moment_center.z());
        return d;
      });
  py::class_<PyMachPoint>(m, "MachPoint")
      .def_property_readonly("mach", [](const PyMachPoint& p) { return p.point->mach(); })
      .def_property_readonly("CN_alpha", [](const PyMachPoint& p) { return p.point->CN_alpha(); })
      .def_property_readonly("Cm_alpha", [](const PyMachPoint& p) { return p.point->Cm_alpha(); })
      .def_property_readonly("xcp", [](const PyMachPoint& p) { return p.point->xcp(); })
      .def_property_readonly("choices",
                             [](const PyMachPoint& p) {
                               py::list l;
                               for (const auto& c : p.job->choices) l.append(py::make_tuple(c.key, c.value, c.reason));
                               for (const auto& c : p.point->choices())
                                 l.append(py::make_tuple(c.key, c.value, c.reason));
                               return l;
                             })
      .def("solve", &Solve, py::arg("alpha_deg"), py::arg("beta_deg") = 0.0, py::arg("fields") = false)
      .def("harmonic", &Harmonic, py::arg("k"));
  // Bad input is a ValueError with hypan's message (the file, line and key where there is one).
  py::register_exception<hypan::batch::JobError>(m, "JobError", PyExc_ValueError);
  py::register_exception<hypan::engine::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<hypan::engine::ResourceLimitError>(m, "ResourceLimitError", PyExc_MemoryError);
}
