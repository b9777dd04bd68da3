#pragma once
// Job files (TOML): parsing and validation of everything before any work starts.
// Every error names the file, line and key. Keys are documented in jobs/README.md.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/lifting/planar_lifting_surface.h"

namespace hypan::batch {

// A job that cannot run; what() reads "FILE:LINE:COL: message".
class JobError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One case of an explicit list ([[case]] tables), instead of the [flow] cross product.
struct ExplicitCase {
  double mach = 0, alpha_deg = 0, beta_deg = 0, k = 0;
  // The case's own flight condition (a trajectory point): given in every [[case]] or in none.
  std::optional<double> reynolds_number, altitude_m;
};

// The flight condition ([flow] keys; docs/viscous.md): with a Reynolds number or an altitude, panel
// models add skin friction; without, the run is inviscid.
struct FlightSpec {
  std::optional<double> reynolds_number;     // ρ∞ V∞ L_ref / μ∞, on the reference length
  std::optional<double> altitude_m;          // the 1976 standard atmosphere, with reference_length_m
  std::optional<double> reference_length_m;  // the reference length in metres (with altitude_m)
  std::optional<double> temperature_k;       // T∞ with reynolds_number (empty: kDefaultTemperatureK)
  double wall_temperature_ratio = 1.0;       // T_w / T_aw
  std::string transition = "turbulent";      // "turbulent", "laminar", or "reynolds" (transition_reynolds)
  double transition_reynolds = 0;
  bool Viscous() const { return reynolds_number.has_value() || altitude_m.has_value(); }
};
// T∞ when only a Reynolds number is given: the 1976 standard atmosphere's 11–20 km layer.
inline constexpr double kDefaultTemperatureK = 216.65;

struct FlowSpec {
  std::vector<double> mach;
  std::string mach_location;  // "FILE:LINE:COL" of the mach key, for messages about a Mach number
  std::vector<double> alpha_deg{0.0};
  std::vector<double> beta_deg{0.0};
  std::vector<double> k{0.0};
  double gamma = 1.4;
  FlightSpec flight;
  // [[case]] tables: then mach and k hold their distinct values (first appearance order) and
  // the angles of a (mach, k) group are its listed cases.
  std::vector<ExplicitCase> cases;
  // "reynolds_number" or "altitude_m" when the [[case]] tables give it (every one), else empty.
  std::string case_flight_key;

  // mach and k from the [[case]] tables: their distinct values in order of first appearance.
  void GroupCases();
  // The (alpha_deg, beta_deg) of the (mach, k) group, in case order: the cross product of the
  // sweeps, or the explicit cases of that group (possibly none).
  std::vector<std::pair<double, double>> AnglesOf(double mach_value, double k_value) const;
};

struct ReferenceSpec {
  std::optional<double> area;    // empty: the body's base area
  std::optional<double> length;  // empty: the body's length
  std::array<double, 3> moment_center{0.0, 0.0, 0.0};
};

// kAuto: kCorrelation with a flight condition ([flow] reynolds_number or altitude_m), else kNone.
enum class BasePressure { kAuto, kNone, kVacuum, kValue, kCorrelation };

// "auto" (the default of steady_euler, influence_mach, compressibility_axis): resolved per body
// and Mach number from the geometry and flow (engine/hypersonic/method_defaults.h), the choice and its
// reason recorded in the results.
struct MethodSpec {
  std::string model = "unified";
  // The linearised tangency condition (engine LinearBoundaryCondition): "tangency" (exact
  // tangency, the default), "mass-flux" (PAN AIR, MachLine) or "radial" (classical v_r = U tan σ).
  std::string boundary_condition = "tangency";
  // Panels facing the stream beyond a cone's shock detachment (flat faces, spherical caps):
  // "modified-newtonian" (Cp_max sin²θ, Cp_max behind a normal shock; the default), "newtonian"
  // (2 sin²θ) or "none" (they fail the case as superinclined). docs/blunt-bodies.md.
  std::string blunt_faces = "modified-newtonian";
  // The rest of the spherical cap a blunt face lies on: "newtonian" (the blunt-face model, the
  // default) or "unified" (panels below the detachment half-angle stay the unified model's).
  std::string spherical_cap = "newtonian";
  // The linear problem's compressibility axis (the Mach cones' axis; docs/steady-linear.md,
  // "Compressibility axis"): "body" (x̂), "nose" (a bent nose's own axis; x̂ on other bodies),
  // "vector" (compressibility_direction, body axes), each one matrix per Mach number for every
  // flow angle; or "wind" (each case's free stream, one matrix per case). Not "body": steady only.
  // "auto": "nose" on a bent nose in steady jobs, else "body".
  std::string compressibility_axis = "auto";
  std::array<double, 3> compressibility_direction{1.0, 0.0, 0.0};
  // The two triangles of each planar quad share one source strength (engine/geometry/planar_quads.h);
  // false: every triangle its own (for discretisation studies).
  bool planar_quads = true;
  std::string pressure = "isentropic";  // linear, slender-body, second-order, isentropic
  // Loads on the base component: none (forebody only), the vacuum limit, a given Cp, or the
  // published correlation (engine/viscous/base_pressure.h).
  BasePressure base_pressure = BasePressure::kAuto;
  double base_cp = 0;
  // With a flight condition: "effective-body" solves the pressures on the displacement body (the
  // panels moved out by the zero-incidence boundary layer's δ*, engine/viscous/displacement_body.h);
  // "none" (the default): the panels as given. docs/viscous.md, "Displacement".
  std::string displacement = "none";
  // Jorgensen's viscous crossflow in the steady loads (engine/viscous/viscous_crossflow.h): "auto"
  // (the default) with a flight condition on a body, else none; "jorgensen"; "none".
  // docs/viscous.md, "Viscous crossflow".
  std::string crossflow = "auto";
  double harmonic_tolerance = 1e-4;  // the harmonic kernel's expansion tolerance
  int harmonic_max_level = 4;        // its subdivision limit (4^level sub-triangles)
  // model = "unified" (docs/unified-model.md): the equivalent Mach number ("shock": 1/sin of the
  // apex cone's shock angle; "surface": the Mach number on that cone; or a number), the Mach
  // number of the harmonic time terms ("equivalent": M_e; "physical": M∞), the rotationality
  // correction on or off, the smallest local cone it corrects, and the Euler side of the steady
  // pressure correction ("shock-expansion": Prandtl–Meyer along chains of compression panels from
  // their first panel's cone; "cone": every panel's own tangent cone, as the paper).
  std::string equivalent_mach = "local";
  double equivalent_mach_value = 0;  // > 1 when equivalent_mach was a number
  std::string k_mapping = "equivalent";
  bool rotationality = true;
  double min_cone_angle_deg = 0.5;
  std::string steady_euler = "auto";  // "auto": shock-expansion where K = M tan δ_max >= 1.4
  // With equivalent_mach = "local": the Mach number of each influence pair, the source's
  // ("source") or the control point's ("receiver", steady only); "auto": receiver in steady jobs
  // where no panel is superinclined at M∞, else source.
  std::string influence_mach = "auto";
  // Memory limit of one model's influence pairs [GB], estimated before they are stored; 0: 80 %
  // of the machine's physical memory (engine::SteadyLinearOptions::memory_limit_bytes).
  double max_memory_gb = 0;
};

// The harmonic problem ([motion]; docs/unsteady-linear.md). Active when any k > 0 or [motion]
// is present.
struct ModeSpec {
  std::string name;
  std::string file;  // displacements at the mesh vertices (CSV or Nastran eigenvector table)
  // Lifting surfaces: a Nastran bulk-data file whose GRID cards are the points of `file`'s grid
  // ids; empty: `file` gives the points' coordinates itself (x, y, z, dx, dy, dz).
  std::string grids;
};
struct MotionSpec {
  bool present = false;                               // a [motion] table was given
  std::optional<double> pivot;                        // x of the pitch/yaw axis; empty: the moment centre's
  std::vector<std::string> rigid{"pitch", "plunge"};  // of pitch, plunge, yaw, side
  std::vector<ModeSpec> modes;
  double rate_factor = 1.0;  // 1: rates per q L/V; 2: per q L/2V ("rate_normalization")
  std::string rate_normalization = "qL/V";
};

struct OutputSpec {
  std::string cp_vtp;   // panel Cp of every case as a .vtp file ("" = none); --cp overrides
  bool store_cp = true;  // --out: keep every case's panel Cp in /cp (large sweeps may not want it)
};

// A [[surface]] table: thin lifting surfaces (fins, wings), docs/lifting-surfaces.md. Planform in
// the surface's own plane: chords along x, span outward from the root chord along
// ê = (0, cos roll, sin roll); its normal n = x̂ × ê is the positive side of its loads and of a
// deflection (a right-handed rotation about ê, leading edge toward n). `count` surfaces are spaced
// equally in roll from `roll_deg`.
struct SurfaceSpec {
  std::string name;  // its component name (count > 1: name_1, name_2, ...)
  double root_chord = 0, tip_chord = 0, span = 0;
  std::optional<double> sweep_deg;  // leading edge; empty: the sweep that makes the trailing edge straight
  double x_root_le = 0;
  double root_offset = 0;  // of the root chord from the body axis
  bool root_offset_given = false;  // on a body: it must be the body's radius there (the default)
  int count = 1;
  double roll_deg = 0;
  std::string airfoil = "flat";  // "flat", "double-wedge", "biconvex"
  double thickness_ratio = 0;
  double deflection_deg = 0;      // all-moving
  // count = 2: "roll" turns each surface in its own sense (the mirror image oppositely: a roll
  // control), "pitch" both in the plane's sense (a pitch or yaw control). It also sets the sense of
  // the mirror image's hinge moment.
  std::string deflection_mode = "roll";
  // The sense (+1 or -1 along the plane's normal) in which surface `own` (0, or 1 the mirror image)
  // deflects and counts its hinge moment.
  double DeflectionSign(int own) const { return own == 0 || deflection_mode == "pitch" ? 1.0 : -1.0; }
  std::optional<double> hinge_x;  // empty: the root chord's mid-point
  int chordwise_panels = 16, spanwise_panels = 16;
  std::string location;  // "FILE:LINE:COL" of the table, for messages
  double TanSweep() const;
  double HingeX() const { return hinge_x.value_or(x_root_le + 0.5 * root_chord); }
  double Area() const { return 0.5 * (root_chord + tip_chord) * span; }  // one surface
  double MeanAerodynamicChord() const;
};
// A table's planform in its plane (span coordinate along its roll direction): count = 1 from
// root_offset outward; otherwise the planar wing (a cruciform's planes are two of them).
engine::Planform PlanformOf(const SurfaceSpec& s);

// The planes a job's [[surface]] tables lie in, in job order: a table of count 1 or 2 in the plane
// of its roll_deg, a cruciform (count 4) in that one and the one turned 90 deg. Each plane: the
// roll_deg of its first table there (its span direction), its tables in job order and, for each,
// whether the plane is that cruciform's second (the same plane turned either way is one plane).
struct PlaneOfTables {
  double roll_deg = 0;
  std::vector<int> tables;
  std::vector<char> second;
};
std::vector<PlaneOfTables> SurfacePlanes(const std::vector<SurfaceSpec>& surfaces);

// A [body] parameter given as a sweep (list or range): every value is a body of its own.
struct BodySweepAxis {
  std::string key;  // e.g. "cylinder_length"
  std::vector<double> values;
};

// One body and flight condition of a job with swept [body] or flight-condition parameters, and
// the values that make it.
struct BodyVariant {
  engine::BodySpec spec;
  std::vector<std::pair<std::string, double>> values;  // (key, value) per axis, in axis order
  FlightSpec flight;                                   // the job's, with this variant's swept values
  // [[case]] tables with their own flight condition: the cases of this variant's value.
  std::optional<std::vector<ExplicitCase>> cases;
};

struct Job {
  std::string path;
  std::string text;  // the job file as read, for provenance
  engine::BodySpec body;              // the first body (every body when nothing is swept)
  std::vector<BodySweepAxis> body_sweep;  // swept [body] parameters, in file order
  // Swept flight-condition keys ([flow] reynolds_number or altitude_m), after the body's axes.
  std::vector<BodySweepAxis> flight_sweep;
  FlowSpec flow;
  ReferenceSpec reference;
  MethodSpec method;
  MotionSpec motion;
  OutputSpec output;
  std::vector<SurfaceSpec> surfaces;  // [[surface]] tables
  // The harmonic problem is solved (panel models): some k > 0, or a [motion] table. Set when the
  // job is parsed, so that the copies a sweep makes for one (mach, k) group keep it.
  bool harmonic = false;
  bool Unsteady() const { return harmonic; }
};

// kRun: everything `hypan run` needs ([flow], a model that fits the body). kGeometry: only
// [body] matters (`hypan mesh`); [flow] may be absent, and is still validated when present.
enum class JobPurpose { kRun, kGeometry };

// Highest free-stream Mach number a panel model (linear, unified) accepts. The method is built
// and validated to M 20; CN_alpha of an ogive-cylinder changes by 1 % from M 50 to 70
// (hypersonic independence) and the unified model loses precision from about M 200 (its
// equivalent-Mach transformation subtracts nearly equal numbers), so beyond M 50 a case is
// refused rather than computed.
inline constexpr double kMaxPanelMach = 50.0;

// The job must be a regular file of at most kMaxJobFileBytes (not a device or a folder).
inline constexpr std::uintmax_t kMaxJobFileBytes = std::uintmax_t{64} << 20;
Job ParseJobFile(const std::string& path, JobPurpose purpose = JobPurpose::kRun);
Job ParseJobText(const std::string& text, const std::string& source_name,
                 JobPurpose purpose = JobPurpose::kRun);

// Every body and flight condition of the job: the cross product of the swept [body] parameters and
// then of the swept flight-condition keys (one when none).
std::vector<BodyVariant> BodyVariants(const Job& job);
// The [body] keys that accept a list or range.
const std::vector<std::string>& SweepableBodyKeys();
// The [flow] flight-condition keys that accept a list or range.
const std::vector<std::string>& SweepableFlightKeys();
// Both, bodies first: the swept-parameter columns of the results (SweptColumn names them).
const std::vector<std::string>& SweptParameterKeys();
bool IsFlightKey(const std::string& key);
// "body_<key>" for a [body] key, "flight_<key>" for a flight-condition key.
std::string SweptColumn(const std::string& key);

// The models `hypan run` accepts today; the cone models need [body] kind = "cone".
const std::vector<std::string>& KnownModels();
const std::vector<std::string>& KnownPressureRules();
bool IsConeModel(const std::string& model);
// A job whose model runs on body panels: not a cone model, and a body ([body] kind != "none").
bool HasBodyPanels(const Job& job);

}  // namespace hypan::batch
