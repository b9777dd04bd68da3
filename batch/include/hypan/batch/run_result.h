#pragma once
// What `hypan run` produces, whatever the model: one row per case, one derivatives row per
// (mach, k), and optionally the panel pressures of every case.
#include <algorithm>
#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hypan::batch {

// Body-axis loads: x downstream, y starboard, z up. CN along +z, CA along +x, CY along +y;
// Cm nose-up, Cn nose-right, Cl right-wing-down (the usual missile/aircraft senses).
struct CaseResult {
  double mach = 0, alpha_deg = 0, beta_deg = 0, k = 0;
  std::string status = "ok";  // "ok" or "failed"
  std::string message;
  double CN = 0, CA = 0, CY = 0, CL = 0, CD = 0, Cm = 0, Cn = 0, Cl = 0, xcp = 0;
  // CA = CA_pressure + CA_friction + CA_base: the forebody's pressure, the skin friction (with a
  // flight condition, else 0) and the base's pressure (with base_pressure, else 0).
  double CA_pressure = 0, CA_friction = 0, CA_base = 0;
  // The viscous crossflow's part of CN and Cm ([method] crossflow, docs/viscous.md; else 0).
  double CN_crossflow = 0, Cm_crossflow = 0;
  std::optional<double> Ch;  // hinge moment of the hinged component (bent nose), nose-up positive
  // Panel models: the body-axis loads of each component (same reference and moment centre;
  // the base only when base_pressure is set).
  struct ComponentLoads {
    std::string name;
    double CN = 0, CA = 0, CY = 0, Cm = 0, Cn = 0, Cl = 0;
    // A lifting surface's hinge moment about its hinge line, positive in the sense of a positive
    // deflection (docs/lifting-surfaces.md), on q S_ref L_ref.
    std::optional<double> Ch;
  };
  std::vector<ComponentLoads> components;
  std::vector<std::pair<std::string, double>> body;  // the swept [body] parameters of this case
  // The harmonic problem (k > 0): complex loads per unit generalized coordinate of each motion
  // (pitch θ [rad], plunge ζ = Z/L_ref, yaw ψ [rad], side η = Y/L_ref, modes per their units),
  // about the mean flow of this case; moments about the moment centre.
  struct MotionLoads {
    std::string name;
    std::complex<double> CN, CA, CY, Cm, Cn, Cl;
    std::optional<std::complex<double>> Ch;
    // Lifting surfaces: each surface's hinge moment per unit motion (JSON only), by component name.
    std::vector<std::pair<std::string, std::complex<double>>> component_Ch;
  };
  std::vector<MotionLoads> motions;
  // Generalized aerodynamic forces Q_ij (row i: the mode doing work, column j: the motion whose
  // pressure acts), on q∞ S_ref L_ref, over `motions` in order.
  std::vector<std::vector<std::complex<double>>> gaf;
  // With a body sweep: this body's S_ref and L_ref ("base" and "body" resolve per body).
  double reference_area = 0, reference_length = 0;
};

// A case's real coefficients by name, in output order (the JSON keys, the finite-value check).
inline std::vector<std::pair<const char*, double>> NamedCoefficients(const CaseResult& c) {
  return {{"CN", c.CN},
          {"CA", c.CA},
          {"CY", c.CY},
          {"CL", c.CL},
          {"CD", c.CD},
          {"Cm", c.Cm},
          {"Cn", c.Cn},
          {"Cl", c.Cl},
          {"xcp", c.xcp},
          {"CA_pressure", c.CA_pressure},
          {"CA_friction", c.CA_friction},
          {"CA_base", c.CA_base},
          {"CN_crossflow", c.CN_crossflow},
          {"Cm_crossflow", c.Cm_crossflow}};
}

// Per-radian static derivatives about the moment centre; xcp from the apex over L_ref.
struct DerivativeRow {
  double mach = 0, k = 0;
  std::string status = "ok";
  std::string message;
  double CN_alpha = 0, Cm_alpha = 0, xcp = 0;
  // Per radian of sideslip at zero incidence (full bodies and lifting surfaces; a half body holds
  // no antisymmetric flow).
  struct Sideslip {
    double CY_beta = 0, Cn_beta = 0, Cl_beta = 0;
  };
  std::optional<Sideslip> sideslip;
  std::vector<std::pair<std::string, double>> body;  // the swept [body] parameters of this row
  // Dynamic derivatives from pitch and plunge about the pivot at this k (k = 0: the k -> 0 limit,
  // evaluated at k_eval), at alpha = beta = 0; rates per q L_ref/V (or per q L_ref/2V, see
  // rate_normalization). Present when the job solves pitch and plunge.
  struct Dynamic {
    double k_eval = 0;
    double CNq_plus_CNalphadot = 0, Cmq_plus_Cmalphadot = 0, CN_alphadot = 0, Cm_alphadot = 0, CN_q = 0, Cm_q = 0;
  };
  std::optional<Dynamic> dynamic;
  // With yaw (roll) among the motions: its damping at α = β = 0 and the same k_eval, Im(C)/k per
  // unit rate r L_ref/V (p L_ref/V), times rate_factor: yaw gives C_r − C_β̇ (β = −ψ), roll C_p.
  struct Damping {
    double CY = 0, Cn = 0, Cl = 0;
  };
  std::optional<Damping> yaw_damping, roll_damping;
  // model = "unified": the equivalent Mach number, the superinclination margin it leaves
  // (1 - β_e tan δ at the steepest active panel) and the rotationality-corrected and clamped
  // (local cone beyond the attached range at M∞) panel counts.
  struct Unified {
    double mach_equivalent = 0, superinclination_margin = 0;
    double corrected_panels = 0, clamped_panels = 0;
  };
  std::optional<Unified> unified;
  // The [method] options left to hypan ("auto") as resolved for this row, and why
  // (engine/hypersonic/method_defaults.h): e.g. {"steady_euler", "shock-expansion", "K = ... >= 1.4"}.
  struct MethodChoice {
    std::string key, value, reason;
  };
  std::vector<MethodChoice> choices;
};

// Panel pressure coefficients of one case (panel models only), in the mesh's panel order.
struct CpField {
  std::string name;  // e.g. "Cp M=3 alpha=2 beta=0"
  std::vector<double> cp;
};

struct RunResult {
  std::vector<CaseResult> cases;
  std::vector<DerivativeRow> derivatives;
  double reference_area = 0, reference_length = 0;
  std::vector<CpField> cp_fields;  // filled when asked for
  std::vector<std::string> warnings;  // about the bodies (e.g. re-oriented mesh normals), once each
  // With keep_cp, per k > 0 case: every motion's complex panel Cp, motion-major ([motion][panel]).
  std::vector<std::vector<std::complex<double>>> motion_cp;
};

// Adds the warnings not yet in r (each is said once however many bodies or groups share it).
inline void AddWarnings(RunResult& r, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    if (std::find(r.warnings.begin(), r.warnings.end(), w) == r.warnings.end()) r.warnings.push_back(w);
}

// A case row holding its inputs; failed with the reason of its (mach, k) row when that failed.
inline CaseResult StartCase(double mach, double alpha_deg, double beta_deg, double k, const DerivativeRow& d) {
  CaseResult r;
  r.mach = mach;
  r.alpha_deg = alpha_deg;
  r.beta_deg = beta_deg;
  r.k = k;
  r.status = d.status;
  if (d.status != "ok") r.message = d.message;
  r.body = d.body;
  return r;
}

}  // namespace hypan::batch
