#include "hypan/batch/result_sum.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace hypan::batch {
namespace {

// The two parts' messages, each said once and named by its part where they differ.
std::string JoinMessages(const std::string& a, const std::string& b, const std::string& first,
                         const std::string& second) {
  if (a == b) return a;
  std::string out = a.empty() ? "" : fmt::format("{}: {}", first, a);
  if (!b.empty()) out += fmt::format("{}{}: {}", out.empty() ? "" : "; ", second, b);
  return out;
}

template <class T>
void Combine(std::vector<T>& x, const std::vector<T>& y, bool interleave) {
  if (!interleave || x.size() != y.size()) {
    x.insert(x.end(), y.begin(), y.end());
    return;
  }
  std::vector<T> out;
  for (std::size_t i = 0; i < x.size(); ++i) out.push_back(x[i]), out.push_back(y[i]);
  x = std::move(out);
}

void AddDamping(std::optional<DerivativeRow::Damping>& x, const std::optional<DerivativeRow::Damping>& y) {
  if (x && y) x->CY += y->CY, x->Cn += y->Cn, x->Cl += y->Cl;
}

}  // namespace

void AddResults(RunResult& a, const RunResult& b, const engine::LoadReference& ref, const std::string& a_name,
                const std::string& b_name, bool interleave_components) {
  if (a.derivatives.size() != b.derivatives.size() || a.cases.size() != b.cases.size())
    throw std::logic_error(fmt::format("{} and {} solved different rows ({} and {} rows, {} and {} cases)", a_name,
                                       b_name, a.derivatives.size(), b.derivatives.size(), a.cases.size(),
                                       b.cases.size()));
  for (std::size_t i = 0; i < a.derivatives.size(); ++i) {
    DerivativeRow& x = a.derivatives[i];
    const DerivativeRow& y = b.derivatives[i];
    if (x.mach != y.mach || x.k != y.k)
      throw std::logic_error(fmt::format("{} row (M {}, k {}) meets {} row (M {}, k {})", a_name, x.mach, x.k, b_name,
                                         y.mach, y.k));
    if (y.status != "ok") x.status = y.status;
    x.message = JoinMessages(x.message, y.message, a_name, b_name);
    x.CN_alpha += y.CN_alpha, x.Cm_alpha += y.Cm_alpha;
    x.xcp = engine::CentreOfPressure(ref, x.CN_alpha, 0.0, x.Cm_alpha, x.xcp);  // CA_alpha: 0 at alpha = 0
    if (x.sideslip && y.sideslip)
      x.sideslip->CY_beta += y.sideslip->CY_beta, x.sideslip->Cn_beta += y.sideslip->Cn_beta,
          x.sideslip->Cl_beta += y.sideslip->Cl_beta;
    if (x.dynamic && y.dynamic) {
      auto& d = *x.dynamic;
      const auto& e = *y.dynamic;
      d.CNq_plus_CNalphadot += e.CNq_plus_CNalphadot, d.Cmq_plus_Cmalphadot += e.Cmq_plus_Cmalphadot;
      d.CN_alphadot += e.CN_alphadot, d.Cm_alphadot += e.Cm_alphadot, d.CN_q += e.CN_q, d.Cm_q += e.Cm_q;
    }
    AddDamping(x.yaw_damping, y.yaw_damping);
    AddDamping(x.roll_damping, y.roll_damping);
    for (const DerivativeRow::MethodChoice& c : y.choices)
      if (std::none_of(x.choices.begin(), x.choices.end(),
                       [&](const DerivativeRow::MethodChoice& o) { return o.key == c.key && o.value == c.value; }))
        x.choices.push_back(c);
  }
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    CaseResult& x = a.cases[i];
    const CaseResult& y = b.cases[i];
    if (x.mach != y.mach || x.k != y.k || x.alpha_deg != y.alpha_deg || x.beta_deg != y.beta_deg)
      throw std::logic_error(fmt::format("{} case (M {}, alpha {}) meets {} case (M {}, alpha {})", a_name, x.mach,
                                         x.alpha_deg, b_name, y.mach, y.alpha_deg));
    if (y.status != "ok") x.status = y.status;
    x.message = JoinMessages(x.message, y.message, a_name, b_name);
    x.CN += y.CN, x.CA += y.CA, x.CY += y.CY, x.CL += y.CL, x.CD += y.CD;
    x.Cm += y.Cm, x.Cn += y.Cn, x.Cl += y.Cl;
    x.CA_pressure += y.CA_pressure, x.CA_friction += y.CA_friction, x.CA_base += y.CA_base;
    x.CN_crossflow += y.CN_crossflow, x.Cm_crossflow += y.Cm_crossflow;
    // Without a normal force a case's x_cp is its summed row's, as a single part's is its row's.
    double row_xcp = x.xcp;
    for (const DerivativeRow& d : a.derivatives)
      if (d.mach == x.mach && d.k == x.k) row_xcp = d.xcp;
    x.xcp = engine::CentreOfPressure(ref, x.CN, x.CA, x.Cm, row_xcp);
    Combine(x.components, y.components, interleave_components);
    for (std::size_t m = 0; m < x.motions.size() && m < y.motions.size(); ++m) {
      auto& u = x.motions[m];
      const auto& v = y.motions[m];
      u.CN += v.CN, u.CA += v.CA, u.CY += v.CY, u.Cm += v.Cm, u.Cn += v.Cn, u.Cl += v.Cl;
      Combine(u.component_Ch, v.component_Ch, interleave_components);
    }
    for (std::size_t r = 0; r < x.gaf.size() && r < y.gaf.size(); ++r)
      for (std::size_t c = 0; c < x.gaf[r].size() && c < y.gaf[r].size(); ++c) x.gaf[r][c] += y.gaf[r][c];
  }
  AddWarnings(a, b.warnings);
}

}  // namespace hypan::batch
