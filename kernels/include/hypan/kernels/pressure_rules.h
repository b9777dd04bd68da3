#pragma once
// Pressure coefficient from the perturbation velocity (u, v, w) per unit free-stream speed U,
// relative to the reference velocity U x̂ of the linearisation (x: the compressibility axis; the
// total velocity is U(1 + u, v, w)), by the linear, slender-body, second-order or isentropic
// rule, with the vacuum limit Cp >= -2/(gamma M^2) enforced and flagged. The second-order rule
// is the isentropic one expanded to second order in (u, v, w); docs/steady-linear.md.
#include <algorithm>
#include <cmath>

namespace hypan::kernels {

enum class PressureRule { kLinear, kSlenderBody, kSecondOrder, kIsentropic };

struct PressureValue {
  double cp = 0;
  bool vacuum_limited = false;  // the rule gave less than vacuum; cp is the vacuum value
};

inline double VacuumCp(double mach, double gamma) { return -2.0 / (gamma * mach * mach); }

inline PressureValue PressureCoefficient(PressureRule rule, double u, double v, double w, double mach,
                                         double gamma) {
  const double m2 = mach * mach;
  double cp = 0;
  switch (rule) {
    case PressureRule::kLinear:
      cp = -2 * u;
      break;
    case PressureRule::kSlenderBody:
      cp = -2 * u - (v * v + w * w);
      break;
    case PressureRule::kSecondOrder:
      cp = -2 * u - ((1 - m2) * u * u + v * v + w * w);
      break;
    case PressureRule::kIsentropic: {
      const double speed2 = (1 + u) * (1 + u) + v * v + w * w;  // |V|^2 / U^2
      const double base = 1 + 0.5 * (gamma - 1) * m2 * (1 - speed2);
      if (!(base > 0)) return {VacuumCp(mach, gamma), true};
      cp = 2 / (gamma * m2) * (std::pow(base, gamma / (gamma - 1)) - 1);
      break;
    }
  }
  const double vac = VacuumCp(mach, gamma);
  if (!(cp >= vac)) return {vac, true};  // also catches NaN
  return {cp, false};
}

// Cp and its partial derivatives with respect to u, v, w (zero where the vacuum limit holds), for
// derivatives by the chain rule: the velocity is linear in alpha, the rules are not. d_t is
// ∂Cp/∂(φ_t/U), the time term of the unsteady Bernoulli equation, which enters the rules as
// |V|² + 2φ_t: isentropic 2 dCp/d|V|²; second-order (Cp = -2(u + φ_t) - |v|² + M²(u + φ_t)²)
// -2 + 2M²u; linear and slender-body -2.
struct PressureGradient {
  PressureValue value;
  double d_u = 0, d_v = 0, d_w = 0, d_t = 0;
};

inline PressureGradient PressureCoefficientGradient(PressureRule rule, double u, double v, double w, double mach,
                                                    double gamma) {
  PressureGradient g;
  g.value = PressureCoefficient(rule, u, v, w, mach, gamma);
  if (g.value.vacuum_limited) return g;
  const double m2 = mach * mach;
  switch (rule) {
    case PressureRule::kLinear:
      g.d_u = -2;
      g.d_t = -2;
      break;
    case PressureRule::kSlenderBody:
      g = {g.value, -2, -2 * v, -2 * w, -2};
      break;
    case PressureRule::kSecondOrder:
      g = {g.value, -2 - 2 * (1 - m2) * u, -2 * v, -2 * w, -2 + 2 * m2 * u};
      break;
    case PressureRule::kIsentropic: {
      // Cp = 2/(g M^2) (base^(g/(g-1)) - 1), base = 1 + (g-1)/2 M^2 (1 - |V|^2):
      // dCp/d|V|^2 = -base^(1/(g-1)), d|V|^2 = 2(1+u) du + 2v dv + 2w dw.
      const double speed2 = (1 + u) * (1 + u) + v * v + w * w;
      const double base = 1 + 0.5 * (gamma - 1) * m2 * (1 - speed2);
      const double d_speed2 = -std::pow(base, 1 / (gamma - 1));
      g.d_u = 2 * (1 + u) * d_speed2;
      g.d_v = 2 * v * d_speed2;
      g.d_w = 2 * w * d_speed2;
      g.d_t = 2 * d_speed2;
      break;
    }
  }
  return g;
}

}  // namespace hypan::kernels
