#include "hypan/batch/report.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace hypan::batch {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// The swept parameters of a row: the [body] ones under "body", the flight condition's under "flight".
void AddSweptJson(nlohmann::json& row, const std::vector<std::pair<std::string, double>>& swept) {
  for (const auto& [k, v] : swept) row[IsFlightKey(k) ? "flight" : "body"][k] = v;
}

nlohmann::json ComplexJson(std::complex<double> c) { return {{"re", c.real()}, {"im", c.imag()}}; }

std::string BodyLine(const std::vector<std::pair<std::string, double>>& body) {
  std::string s;
  for (const auto& [k, v] : body) s += fmt::format("{}{} = {}", s.empty() ? "" : ", ", k, v);
  return s;
}
}

nlohmann::json ConeReportJson(const engine::ConeReport& r) {
  const auto& q = r.query;
  nlohmann::json j;
  j["mach"] = q.mach;
  j["half_angle_deg"] = q.half_angle / kDeg;
  j["gamma"] = q.gamma;
  j["pivot_over_length"] = q.pivot_over_length;
  j["shock_angle_deg"] = r.zero.shock_angle / kDeg;
  j["surface_mach"] = r.zero.surface_mach;
  j["pc_over_pinf"] = r.zero.pc_over_pinf;
  j["cp"] = r.zero.cp;
  j["cp_alpha"] = r.incidence.cp_alpha;
  j["shock_displacement"] = r.incidence.shock_displacement;
  j["cn_alpha"] = r.statics.cn_alpha;
  j["cm_alpha"] = r.statics.cm_alpha;
  j["xcp_over_length"] = r.statics.xcp_over_length;
  j["detachment_half_angle_deg"] = r.detachment_half_angle / kDeg;
  nlohmann::json lin;
  if (r.linear) {
    lin["cp"] = r.linear->cp;
    lin["cp_alpha"] = r.linear->cp_alpha;
    lin["cn_alpha"] = r.linear->statics.cn_alpha;
    lin["cm_alpha"] = r.linear->statics.cm_alpha;
    lin["xcp_over_length"] = r.linear->statics.xcp_over_length;
    lin["superinclined"] = false;
  } else {
    lin["superinclined"] = true;
    lin["message"] = r.linear_note;
  }
  j["linear_potential"] = lin;
  auto dynamic = [](const engine::DynamicDerivatives& d) {
    return nlohmann::json{{"cn_q", d.cn_q},
                          {"cm_q", d.cm_q},
                          {"cn_alphadot", d.cn_alphadot},
                          {"cm_alphadot", d.cm_alphadot},
                          {"cnq_plus_cnalphadot", d.CnqPlusCnalphadot()},
                          {"cmq_plus_cmalphadot", d.CmqPlusCmalphadot()}};
  };
  j.update(dynamic(r.dynamic));  // exact, about the pivot, per q l/V and alphadot l/V
  j["slender_body"] = dynamic(r.slender_dynamic);
  j["warnings"] = r.warnings;
  return j;
}

std::string ConeReportTable(const engine::ConeReport& r) {
  const auto& q = r.query;
  std::string out;
  auto line = [&](const std::string& name, const std::string& exact, const std::string& linear) {
    out += fmt::format("  {:<28} {:>14} {:>14}\n", name, exact, linear);
  };
  auto num = [](double v) { return fmt::format("{:.6f}", v); };
  out += fmt::format("Sharp cone: M = {}, half-angle = {} deg, gamma = {}, pivot x/l = {}\n", q.mach,
                     q.half_angle / kDeg, q.gamma, q.pivot_over_length);
  out += fmt::format("  (reference area = base area, length = axial length; per radian)\n");
  line("", "exact (Euler)", "linear");
  const bool lin = r.linear.has_value();
  const std::string na = "superinclined";
  line("shock angle [deg]", num(r.zero.shock_angle / kDeg), "-");
  line("surface Mach", num(r.zero.surface_mach), "-");
  line("p_c / p_inf", num(r.zero.pc_over_pinf), "-");
  line("Cp_c", num(r.zero.cp), lin ? num(r.linear->cp) : na);
  line("dCp/dalpha (windward)", num(r.incidence.cp_alpha), lin ? num(r.linear->cp_alpha) : na);
  line("CN_alpha", num(r.statics.cn_alpha), lin ? num(r.linear->statics.cn_alpha) : na);
  line("Cm_alpha (about pivot)", num(r.statics.cm_alpha), lin ? num(r.linear->statics.cm_alpha) : na);
  line("x_cp / l", num(r.statics.xcp_over_length), lin ? num(r.linear->statics.xcp_over_length) : na);
  out += fmt::format("  detachment half-angle at this Mach: {:.4f} deg\n", r.detachment_half_angle / kDeg);
  out += "\n  pitch damping about the pivot (per q l/V, alphadot l/V)\n";
  line("", "exact (Euler)", "slender body");
  const auto &d = r.dynamic, &s = r.slender_dynamic;
  line("CN_q", num(d.cn_q), num(s.cn_q));
  line("Cm_q", num(d.cm_q), num(s.cm_q));
  line("CN_alphadot", num(d.cn_alphadot), num(s.cn_alphadot));
  line("Cm_alphadot", num(d.cm_alphadot), num(s.cm_alphadot));
  line("CN_q + CN_alphadot", num(d.CnqPlusCnalphadot()), num(s.CnqPlusCnalphadot()));
  line("Cm_q + Cm_alphadot", num(d.CmqPlusCmalphadot()), num(s.CmqPlusCmalphadot()));
  for (const auto& w : r.warnings) out += "  warning: " + w + "\n";
  if (!lin) out += "  " + r.linear_note + "\n";
  return out;
}

nlohmann::json RunResultJson(const RunResult& r) {
  nlohmann::json cases = nlohmann::json::array(), derivs = nlohmann::json::array();
  for (const auto& c : r.cases) {
    nlohmann::json row{{"mach", c.mach}, {"alpha_deg", c.alpha_deg}, {"beta_deg", c.beta_deg},
                       {"k", c.k},       {"status", c.status},       {"message", c.message}};
    for (const auto& [name, v] : NamedCoefficients(c)) row[name] = v;
    if (c.Ch) row["Ch"] = *c.Ch;
    if (!c.body.empty()) {
      AddSweptJson(row, c.body);
      row["reference"] = {{"area", c.reference_area}, {"length", c.reference_length}};
    }
    if (!c.components.empty()) {
      nlohmann::json comps = nlohmann::json::object();
      for (const auto& k : c.components) {
        comps[k.name] = {{"CN", k.CN}, {"CA", k.CA}, {"CY", k.CY}, {"Cm", k.Cm}, {"Cn", k.Cn}, {"Cl", k.Cl}};
        if (k.Ch) comps[k.name]["Ch"] = *k.Ch;
      }
      row["components"] = comps;
    }
    if (!c.motions.empty()) {
      nlohmann::json motions = nlohmann::json::object();
      std::vector<std::string> names;
      for (const auto& m : c.motions) {
        nlohmann::json mj{{"CN", ComplexJson(m.CN)}, {"CA", ComplexJson(m.CA)}, {"CY", ComplexJson(m.CY)},
                          {"Cm", ComplexJson(m.Cm)}, {"Cn", ComplexJson(m.Cn)}, {"Cl", ComplexJson(m.Cl)}};
        if (m.Ch) mj["Ch"] = ComplexJson(*m.Ch);
        if (!m.component_Ch.empty()) {
          nlohmann::json comps = nlohmann::json::object();
          for (const auto& [name, ch] : m.component_Ch) comps[name] = {{"Ch", ComplexJson(ch)}};
          mj["components"] = comps;
        }
        motions[m.name] = mj;
        names.push_back(m.name);
      }
      row["motions"] = motions;
      nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
      for (const auto& gr : c.gaf) {
        nlohmann::json rr = nlohmann::json::array(), ri = nlohmann::json::array();
        for (const auto& q : gr) {
          rr.push_back(q.real());
          ri.push_back(q.imag());
        }
        re.push_back(rr);
        im.push_back(ri);
      }
      row["gaf"] = {{"modes", names}, {"re", re}, {"im", im}};
    }
    cases.push_back(row);
  }
  for (const auto& d : r.derivatives) {
    nlohmann::json row{{"mach", d.mach}, {"k", d.k}, {"status", d.status}, {"message", d.message},
                       {"CN_alpha", d.CN_alpha}, {"Cm_alpha", d.Cm_alpha}, {"xcp", d.xcp}};
    if (!d.body.empty()) AddSweptJson(row, d.body);
    if (d.sideslip) {
      row["CY_beta"] = d.sideslip->CY_beta;
      row["Cn_beta"] = d.sideslip->Cn_beta;
      row["Cl_beta"] = d.sideslip->Cl_beta;
    }
    if (d.dynamic) {
      const auto& y = *d.dynamic;
      row["k_eval"] = y.k_eval;
      row["CNq_plus_CNalphadot"] = y.CNq_plus_CNalphadot;
      row["Cmq_plus_Cmalphadot"] = y.Cmq_plus_Cmalphadot;
      row["CN_alphadot"] = y.CN_alphadot;
      row["Cm_alphadot"] = y.Cm_alphadot;
      row["CN_q"] = y.CN_q;
      row["Cm_q"] = y.Cm_q;
    }
    if (d.yaw_damping) {
      row["CYr_minus_CYbetadot"] = d.yaw_damping->CY;
      row["Cnr_minus_Cnbetadot"] = d.yaw_damping->Cn;
      row["Clr_minus_Clbetadot"] = d.yaw_damping->Cl;
    }
    if (d.roll_damping) {
      row["CY_p"] = d.roll_damping->CY;
      row["Cn_p"] = d.roll_damping->Cn;
      row["Cl_p"] = d.roll_damping->Cl;
    }
    if (d.unified) {
      const auto& u = *d.unified;
      row["mach_equivalent"] = u.mach_equivalent;
      row["superinclination_margin"] = u.superinclination_margin;
      row["corrected_panels"] = u.corrected_panels;
      row["clamped_panels"] = u.clamped_panels;
    }
    if (!d.choices.empty()) {  // the "auto" [method] options as resolved here, and why
      nlohmann::json method = nlohmann::json::object(), reasons = nlohmann::json::object();
      for (const auto& c : d.choices) {
        method[c.key] = c.value;
        reasons[c.key] = c.reason;
      }
      row["method"] = method;
      row["method_reasons"] = reasons;
    }
    derivs.push_back(row);
  }
  return {{"cases", cases},
          {"derivatives", derivs},
          {"reference", {{"area", r.reference_area}, {"length", r.reference_length}}},
          {"warnings", r.warnings}};
}

std::string RunResultTable(const Job& job, const RunResult& r) {
  const std::string body = job.body.kind == "cone"
                               ? fmt::format("{} deg cone, length {}", job.body.half_angle_deg, job.body.length)
                               : fmt::format("body kind {}", job.body.kind);
  std::string out = fmt::format(
      "{}: {}; model {}; S_ref = {:.6g}, L_ref = {:.6g}, moment centre [{}, {}, {}]\n", job.path, body,
      job.method.model, r.reference_area, r.reference_length, job.reference.moment_center[0],
      job.reference.moment_center[1], job.reference.moment_center[2]);
  const bool hinge = std::any_of(r.cases.begin(), r.cases.end(), [](const CaseResult& c) { return c.Ch.has_value(); });
  const bool friction = std::any_of(r.cases.begin(), r.cases.end(),
                                    [](const CaseResult& c) { return c.status == "ok" && c.CA_friction != 0; });
  out += fmt::format("{:>7} {:>7} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7}{}{}  {}\n", "mach", "alpha", "beta",
                     "CN", "CA", "CY", "CL", "CD", "Cm", "xcp", hinge ? fmt::format(" {:>9}", "Ch") : "",
                     friction ? fmt::format(" {:>9}", "CA_fric") : "", "status");
  const std::vector<std::pair<std::string, double>>* current_body = nullptr;
  for (const auto& c : r.cases) {
    if (!c.body.empty() && (!current_body || *current_body != c.body)) {
      current_body = &c.body;
      const auto flight = [](const auto& kv) { return IsFlightKey(kv.first); };
      const bool all = std::all_of(c.body.begin(), c.body.end(), flight);
      const bool some = std::any_of(c.body.begin(), c.body.end(), flight);
      out += fmt::format("  {}: {} (S_ref = {:.6g}, L_ref = {:.6g})\n",
                         all    ? "flight"
                         : some ? "body and flight"
                                : "body",
                         BodyLine(c.body), c.reference_area, c.reference_length);
    }
    if (c.status != "ok") {
      out += fmt::format("{:>7.3f} {:>7.2f} {:>7.2f}  {}: {}\n", c.mach, c.alpha_deg, c.beta_deg,
                         c.status, c.message);
      continue;
    }
    out += fmt::format(
        "{:>7.3f} {:>7.2f} {:>7.2f} {:>9.5f} {:>9.5f} {:>9.5f} {:>9.5f} {:>9.5f} "
        "{:>9.5f} {:>7.4f}{}{}  {}{}\n",
        c.mach, c.alpha_deg, c.beta_deg, c.CN, c.CA, c.CY, c.CL, c.CD, c.Cm, c.xcp,
        c.Ch ? fmt::format(" {:>9.5f}", *c.Ch) : "", friction ? fmt::format(" {:>9.5f}", c.CA_friction) : "", c.status,
        c.message.empty() ? "" : " (" + c.message + ")");
  }
  const bool motions = std::any_of(r.cases.begin(), r.cases.end(), [](const CaseResult& c) { return !c.motions.empty(); });
  if (motions) {
    // The lateral loads too when a motion is lateral (yaw, side, roll).
    const bool lateral = std::any_of(r.cases.begin(), r.cases.end(), [](const CaseResult& c) {
      return std::any_of(c.motions.begin(), c.motions.end(),
                         [](const auto& m) { return m.name == "yaw" || m.name == "side" || m.name == "roll"; });
    });
    auto complex_column = [](std::complex<double> v) {
      return fmt::format(" {:>10.5f} {:>+10.5f}i", v.real(), v.imag());
    };
    out += "\nharmonic loads per unit motion (in-phase + i out-of-phase), about the moment centre\n";
    out += fmt::format("{:>7} {:>7} {:>6} {:>8} {:>22} {:>22}{}\n", "mach", "alpha", "k", "motion", "CN", "Cm",
                       lateral ? fmt::format(" {:>22} {:>22} {:>22}", "CY", "Cn", "Cl") : "");
    for (const auto& c : r.cases) {
      if (c.status != "ok") continue;  // a failed case has no loads (its row above gives the reason)
      for (const auto& m : c.motions)
        out += fmt::format("{:>7.3f} {:>7.2f} {:>6.3f} {:>8}{}{}{}\n", c.mach, c.alpha_deg, c.k, m.name,
                           complex_column(m.CN), complex_column(m.Cm),
                           lateral ? complex_column(m.CY) + complex_column(m.Cn) + complex_column(m.Cl) : "");
    }
  }
  out += "\nderivatives (per radian, about the moment centre)\n";
  const bool dynamic = std::any_of(r.derivatives.begin(), r.derivatives.end(),
                                   [](const DerivativeRow& d) { return d.dynamic.has_value(); });
  const bool unified = std::any_of(r.derivatives.begin(), r.derivatives.end(),
                                   [](const DerivativeRow& d) { return d.unified.has_value(); });
  out += fmt::format("{:>7} {:>6} {:>10} {:>10} {:>8}{}{}\n", "mach", "k", "CN_alpha", "Cm_alpha", "xcp",
                     dynamic ? fmt::format(" {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}", "CNq+CNad", "Cmq+Cmad",
                                           "CN_ad", "Cm_ad", "CN_q", "Cm_q")
                             : "",
                     unified ? fmt::format(" {:>7} {:>7}", "M_e", "margin") : "");
  for (const auto& d : r.derivatives) {
    if (!d.body.empty()) out += fmt::format("  [{}]", BodyLine(d.body));
    if (d.status != "ok") {
      out += fmt::format("{:>7.3f} {:>6.3f}  {}: {}\n", d.mach, d.k, d.status, d.message);
      continue;
    }
    std::string dyn;
    if (d.dynamic) {
      const auto& y = *d.dynamic;
      dyn = fmt::format(" {:>10.5f} {:>10.5f} {:>10.5f} {:>10.5f} {:>10.5f} {:>10.5f}", y.CNq_plus_CNalphadot,
                        y.Cmq_plus_Cmalphadot, y.CN_alphadot, y.Cm_alphadot, y.CN_q, y.Cm_q);
    }
    const std::string uni =
        d.unified ? fmt::format(" {:>7.3f} {:>7.3f}", d.unified->mach_equivalent, d.unified->superinclination_margin)
                  : "";
    out += fmt::format("{:>7.3f} {:>6.3f} {:>10.5f} {:>10.5f} {:>8.4f}{}{}{}\n", d.mach, d.k, d.CN_alpha, d.Cm_alpha,
                       d.xcp, dyn, uni, d.message.empty() ? "" : "  (" + d.message + ")");
  }
  if (dynamic)
    out += "  rates per q L_ref/V unless the job sets rate_normalization = \"qL/2V\"; k = 0 rows: the k -> 0 limit\n";
  const bool yaw = std::any_of(r.derivatives.begin(), r.derivatives.end(),
                               [](const DerivativeRow&d) { return d.yaw_damping.has_value(); }),
             roll = std::any_of(r.derivatives.begin(), r.derivatives.end(),
                                [](const DerivativeRow&d) { return d.roll_damping.has_value(); });
  // The sideslip columns where they say something (a planar wing's are zero; JSON and HDF5 keep them).
  const bool sideslip = std::any_of(r.derivatives.begin(), r.derivatives.end(), [](const DerivativeRow& d) {
    return d.sideslip && std::max({std::abs(d.sideslip->CY_beta), std::abs(d.sideslip->Cn_beta),
                                   std::abs(d.sideslip->Cl_beta)}) > 1e-9;
  });
  if (sideslip || yaw || roll) {
    out += "\nlateral derivatives (per radian, about the moment centre, at alpha = beta = 0)\n";
    out += fmt::format("{:>7} {:>6}{}{}{}\n", "mach", "k",
                       sideslip ? fmt::format(" {:>10} {:>10} {:>10}", "CY_beta", "Cn_beta", "Cl_beta") : "",
                       yaw ? fmt::format(" {:>10} {:>10} {:>10}", "CYr-CYbd", "Cnr-Cnbd", "Clr-Clbd") : "",
                       roll ? fmt::format(" {:>10} {:>10} {:>10}", "CY_p", "Cn_p", "Cl_p") : "");
    auto three = [](bool has, double a, double b, double c) {
      return has ? fmt::format(" {:>10.5f} {:>10.5f} {:>10.5f}", a, b, c) : fmt::format("{:>33}", "");
    };
    auto damping = [&](const std::optional<DerivativeRow::Damping>& v) {
      return v ? three(true, v->CY, v->Cn, v->Cl) : three(false, 0, 0, 0);
    };
    for (const auto& d : r.derivatives) {
      if (d.status != "ok") continue;  // the row above gives the reason
      const auto& s = d.sideslip;
      out +=
          fmt::format("{:>7.3f} {:>6.3f}{}{}{}\n", d.mach, d.k,
                      sideslip ? three(s.has_value(), s ? s->CY_beta : 0, s ? s->Cn_beta : 0, s ? s->Cl_beta : 0) : "",
                      yaw ? damping(d.yaw_damping) : "", roll ? damping(d.roll_damping) : "");
    }
    if (yaw || roll)
      out +=
          "  yaw: C_r - C_betadot (beta = -psi); roll: C_p (right-wing-down); rates per r L_ref/V, p L_ref/V "
          "unless rate_normalization = \"qL/2V\"\n";
  }
  return out;
}

}  // namespace hypan::batch
