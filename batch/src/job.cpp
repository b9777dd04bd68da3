#include "hypan/batch/job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/gas/standard_atmosphere.h"
#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/mesh_io.h"
#include "hypan/engine/panel/motion.h"
#include "hypan/engine/viscous/surface_friction.h"

namespace hypan::batch {
namespace {

const std::map<std::string, std::vector<std::string>>& ValidKeys() {
  static const std::map<std::string, std::vector<std::string>> keys{
      {"body",
       {"kind", "half_angle_deg", "length", "nose_radius_ratio", "nose_length", "diameter", "cylinder_length",
        "nose_deflection_deg", "hinge_x", "nose_radius", "axial_panels", "circumferential_panels", "base", "symmetry",
        "file", "format", "scale", "translate", "rotate_deg"}},
      {"flow",
       {"mach", "alpha_deg", "beta_deg", "k", "gamma", "reynolds_number", "altitude_m", "reference_length_m",
        "temperature_k", "wall_temperature_ratio", "transition"}},
      {"reference", {"area", "length", "moment_center"}},
      {"method",
       {"model", "pressure", "base_pressure", "harmonic_tolerance", "harmonic_max_level", "equivalent_mach",
        "k_mapping", "rotationality", "min_cone_angle_deg", "steady_euler", "influence_mach", "compressibility_axis",
        "planar_quads", "boundary_condition", "max_memory_gb", "blunt_faces", "spherical_cap", "displacement",
        "crossflow"}},
      {"motion", {"pivot", "rigid", "modes", "rate_normalization"}},
      {"output", {"cp", "store_cp"}},
  };
  return keys;
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// A key as a message shows it: at most 60 characters (an unknown key of 100,000 characters was
// echoed in full).
std::string Shown(const std::string& key) {
  return key.size() <= 60 ? key : key.substr(0, 57) + fmt::format("... ({} characters)", key.size());
}

std::string Nearest(const std::string& word, const std::vector<std::string>& options) {
  return *std::min_element(options.begin(), options.end(), [&](const auto& x, const auto& y) {
    return EditDistance(word, x) < EditDistance(word, y);
  });
}

// Reads one table with location-aware errors.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  std::filesystem::path folder() const { return std::filesystem::path(source_).parent_path(); }

  [[noreturn]] void Fail(const toml::source_region& where, const std::string& message) const {
    throw JobError(fmt::format("{}:{}:{}: {}", source_, where.begin.line, where.begin.column, message));
  }

  void CheckKeys(const toml::table& root) const {
    std::vector<std::string> tables;
    for (const auto& [name, _] : ValidKeys()) tables.push_back(name);
    for (const auto& [key, node] : root) {
      const std::string k(key.str());
      if (k == "case" || k == "surface") {  // [[case]], [[surface]]: arrays of tables, checked where read
        if (!node.is_array_of_tables()) Fail(node.source(), fmt::format("'{0}' must be [[{0}]] tables", k));
        continue;
      }
      const auto it = ValidKeys().find(k);
      if (it == ValidKeys().end())
        Fail(key.source(), fmt::format("unknown table [{}]; did you mean [{}]?", Shown(k), Nearest(k, tables)));
      const toml::table* t = node.as_table();
      if (!t) Fail(node.source(), fmt::format("[{}] must be a table", k));
      for (const auto& [sub, subnode] : *t) {
        const std::string s(sub.str());
        if (std::find(it->second.begin(), it->second.end(), s) == it->second.end())
          Fail(sub.source(),
               fmt::format("unknown key '{}' in [{}]; did you mean '{}'?", Shown(s), k, Nearest(s, it->second)));
      }
    }
  }

  // TOML allows nan and inf; no hypan input is meaningful with them.
  double Number(const toml::node& n, const std::string& name) const {
    const auto v = n.value<double>();
    if (!v) Fail(n.source(), fmt::format("'{}' must be a number", name));
    if (!std::isfinite(*v)) Fail(n.source(), fmt::format("'{}' must be finite (got {})", name, *v));
    return *v;
  }

  // A scalar, a list, or an inline table {start, stop, step} / {start, stop, count}.
  std::vector<double> Sweep(const toml::node& n, const std::string& name) const {
    std::vector<double> out;
    if (const auto* arr = n.as_array()) {
      for (const auto& e : *arr) out.push_back(Number(e, name));
      if (out.empty()) Fail(n.source(), fmt::format("'{}' must not be an empty list", name));
    } else if (const auto* t = n.as_table()) {
      for (const auto& [key, _] : *t) {
        const std::string k(key.str());
        if (k != "start" && k != "stop" && k != "step" && k != "count")
          Fail(key.source(), fmt::format("unknown key '{}' in '{}' range; use start, stop and "
                                         "step or count",
                                         Shown(k), name));
      }
      const auto* start = t->get("start");
      const auto* stop = t->get("stop");
      if (!start || !stop)
        Fail(n.source(), fmt::format("range '{}' needs 'start' and 'stop'", name));
      const double a = Number(*start, name + ".start"), b = Number(*stop, name + ".stop");
      const auto* step = t->get("step");
      const auto* count = t->get("count");
      if ((step != nullptr) == (count != nullptr))
        Fail(n.source(), fmt::format("range '{}' needs exactly one of 'step' or 'count'", name));
      if (count) {
        const auto c = count->value<int64_t>();
        if (!c || *c < 1 || *c > 1000000)
          Fail(count->source(), fmt::format("'{}.count' must be an integer in [1, 1000000]", name));
        for (int64_t i = 0; i < *c; ++i)
          out.push_back(*c == 1 ? a : a + (b - a) * static_cast<double>(i) / static_cast<double>(*c - 1));
      } else {
        const double h = Number(*step, name + ".step");
        if (!(h > 0) || (b - a) / h > 1e6)
          Fail(step->source(), fmt::format("'{}.step' must be > 0 and give at most 1e6 values", name));
        const auto n_steps = static_cast<int64_t>(std::floor((b - a) / h + 1e-9));
        for (int64_t i = 0; i <= n_steps; ++i) out.push_back(a + h * static_cast<double>(i));
        if (out.empty()) Fail(n.source(), fmt::format("range '{}' is empty (stop < start)", name));
      }
    } else {
      out.push_back(Number(n, name));
    }
    return out;
  }

 private:
  std::string source_;
};

void RequireAll(const Reader& r, const toml::node& n, const std::vector<double>& v,
                const std::string& name, const std::function<bool(double)>& ok, const std::string& rule) {
  for (double x : v)
    if (!ok(x)) r.Fail(n.source(), fmt::format("'{}' = {} is invalid: {}", name, x, rule));
}

// Keys of [body] that each kind uses (besides kind); any other key is an error for that kind.
const std::map<std::string, std::vector<std::string>>& KindKeys() {
  static const std::vector<std::string> res{"axial_panels", "circumferential_panels", "base", "symmetry"};
  auto with = [&](std::vector<std::string> v) {
    v.insert(v.end(), res.begin(), res.end());
    return v;
  };
  static const std::map<std::string, std::vector<std::string>> keys{
      {"cone", with({"half_angle_deg", "length"})},
      {"frustum", with({"half_angle_deg", "length", "nose_radius_ratio"})},
      {"ogive-cylinder", with({"nose_length", "diameter", "cylinder_length"})},
      {"cone-cylinder", with({"nose_length", "diameter", "cylinder_length"})},
      {"bent-nose", with({"nose_length", "diameter", "cylinder_length", "nose_deflection_deg", "hinge_x"})},
      {"blunted-cone", with({"half_angle_deg", "length", "nose_radius"})},
      {"blunted-ogive", with({"nose_length", "diameter", "cylinder_length", "nose_radius"})},
      {"mesh", {"file", "format", "scale", "translate", "rotate_deg", "base", "symmetry"}},
      {"none", {}},  // isolated [[surface]] tables
  };
  return keys;
}

std::array<double, 3> Triple(const Reader& r, const toml::node& n, const char* key) {
  const auto* arr = n.as_array();
  if (!arr || arr->size() != 3) r.Fail(n.source(), fmt::format("'{}' must be [x, y, z]", key));
  return {r.Number(*arr->get(0), key), r.Number(*arr->get(1), key), r.Number(*arr->get(2), key)};
}

// kind = "mesh": the file (relative to the job file's folder), its format and the transform.
void ParseMeshKeys(const Reader& r, const toml::table& body, engine::BodySpec& spec) {
  const auto* file = body.get("file");
  if (!file || !file->value<std::string>()) r.Fail(file ? file->source() : body.source(), "kind = \"mesh\" needs 'file' (a string)");
  const std::filesystem::path path(*file->value<std::string>());
  spec.file = (path.is_relative() ? r.folder() / path : path).string();
  if (!std::filesystem::exists(spec.file)) r.Fail(file->source(), fmt::format("mesh file '{}' not found", spec.file));
  if (const auto* n = body.get("format")) {
    const auto f = n->value<std::string>();
    try {
      if (!f) throw engine::InputError("format", "'format' must be a string");
      engine::FormatFromName(*f);
    } catch (const engine::InputError& e) {
      r.Fail(n->source(), e.what());
    }
    spec.format = *f;
  }
  if (const auto* n = body.get("scale")) {
    spec.scale = r.Number(*n, "scale");
    if (!(spec.scale > 0)) r.Fail(n->source(), "'scale' must be > 0");
  }
  if (const auto* n = body.get("translate")) {
    const auto t = Triple(r, *n, "translate");
    spec.translate = {t[0], t[1], t[2]};
  }
  if (const auto* n = body.get("rotate_deg")) {
    const auto t = Triple(r, *n, "rotate_deg");
    spec.rotate_deg = {t[0], t[1], t[2]};
  }
}

double& BodyField(engine::BodySpec& s, const std::string& key) {
  if (key == "half_angle_deg") return s.half_angle_deg;
  if (key == "length") return s.length;
  if (key == "nose_radius_ratio") return s.nose_radius_ratio;
  if (key == "nose_length") return s.nose_length;
  if (key == "diameter") return s.diameter;
  if (key == "cylinder_length") return s.cylinder_length;
  if (key == "nose_deflection_deg") return s.nose_deflection_deg;
  if (key == "hinge_x") return s.hinge_x;
  if (key == "nose_radius") return s.nose_radius;
  throw std::logic_error("not a sweepable body key: " + key);
}

void ParseBody(const Reader& r, const toml::table& body, engine::BodySpec& spec, std::vector<BodySweepAxis>& axes) {
  if (const auto* n = body.get("kind")) {
    const auto kind = n->value<std::string>();
    if (!kind) r.Fail(n->source(), "'kind' must be a string");
    if (!KindKeys().count(*kind)) {
      std::vector<std::string> kinds;
      for (const auto& [k, _] : KindKeys()) kinds.push_back(k);
      r.Fail(n->source(), fmt::format("unknown body kind '{}'; available: \"{}\"; did you mean \"{}\"?",
                                      *kind, fmt::join(kinds, "\", \""), Nearest(*kind, kinds)));
    }
    spec.kind = *kind;
  }
  const auto& allowed = KindKeys().at(spec.kind);
  for (const auto& [key, node] : body) {
    const std::string k(key.str());
    if (k != "kind" && std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      r.Fail(key.source(), fmt::format("'{}' does not apply to kind \"{}\"", k, spec.kind));
  }
  // A scalar, or (sweepable keys) a list or range: the first value now, the rest as an axis.
  auto number = [&](const char* key, double& dst) {
    const auto* n = body.get(key);
    if (!n) return;
    if (n->is_array() || n->is_table()) {
      const std::vector<double> values = r.Sweep(*n, key);
      dst = values.front();
      axes.push_back({key, values});
    } else {
      dst = r.Number(*n, key);
    }
  };
  auto integer = [&](const char* key, int& dst) {
    if (const auto* n = body.get(key)) {
      // is_integer: toml++ would read true as 1 (and a float 12.0 as 12).
      const auto v = n->is_integer() ? n->value<int64_t>() : std::nullopt;
      if (!v || *v < 1 || *v > 100000) r.Fail(n->source(), fmt::format("'{}' must be an integer in [1, 100000]", key));
      dst = static_cast<int>(*v);
    }
  };
  number("half_angle_deg", spec.half_angle_deg);
  number("length", spec.length);
  number("nose_radius_ratio", spec.nose_radius_ratio);
  number("nose_length", spec.nose_length);
  number("diameter", spec.diameter);
  number("cylinder_length", spec.cylinder_length);
  number("nose_deflection_deg", spec.nose_deflection_deg);
  number("hinge_x", spec.hinge_x);
  number("nose_radius", spec.nose_radius);
  integer("axial_panels", spec.axial_panels);
  integer("circumferential_panels", spec.circumferential_panels);
  // Beyond this many triangles no machine holds the influence pairs (they grow with the square:
  // 1e11 pairs, some 4 TB, at 4e6 panels), and the mesh alone takes gigabytes: refused at once.
  constexpr double kMaxTriangles = 4e6;
  if (2.0 * spec.axial_panels * spec.circumferential_panels > kMaxTriangles) {
    const auto* n = body.get("axial_panels") ? body.get("axial_panels") : body.get("circumferential_panels");
    r.Fail(n->source(), fmt::format("axial_panels x circumferential_panels = {} x {} gives {:.3g} triangles, more than "
                                    "{:.0e}: the influence pairs grow with their square (docs/reliability.md)",
                                    spec.axial_panels, spec.circumferential_panels,
                                    2.0 * spec.axial_panels * spec.circumferential_panels, kMaxTriangles));
  }
  if (const auto* n = body.get("base")) {
    const auto b = n->value<std::string>();
    if (!b || (*b != "closed" && *b != "open")) r.Fail(n->source(), "'base' must be \"closed\" or \"open\"");
    spec.closed_base = *b == "closed";
  }
  if (const auto* n = body.get("symmetry")) {
    const auto v = n->value<std::string>();
    if (!v || (*v != "full" && *v != "half")) r.Fail(n->source(), "'symmetry' must be \"full\" or \"half\" (y >= 0)");
    spec.half_body = *v == "half";
  }
  if (spec.kind == "none") return;
  if (spec.kind == "mesh") {
    if (!axes.empty()) r.Fail(body.get(axes.front().key)->source(), "an imported mesh has no parameters to sweep");
    ParseMeshKeys(r, body, spec);
    return;
  }
  // The engine validates the geometry — every body of a sweep; its complaint goes back to the
  // key's line.
  auto validate = [&](const engine::BodySpec& one, const std::string& variant) {
    if (one.kind == "bent-nose" && std::abs(one.nose_deflection_deg) >= 45)
      r.Fail(body.get("nose_deflection_deg")->source(), "'nose_deflection_deg' must lie in (-45, 45)" + variant);
    try {
      engine::BodyProfile(one);
      if (one.kind == "bent-nose" && one.hinge_x >= 0 && !(one.hinge_x > 0 && one.hinge_x < engine::BodyLength(one)))
        throw engine::InputError("hinge_x", "hinge_x must lie strictly inside the body");
    } catch (const engine::InputError& e) {
      const auto* n = body.get(e.field());
      r.Fail(n ? n->source() : body.source(),
             n ? std::string(e.what()) + variant
               : fmt::format("[body] kind = \"{}\" needs '{}' ({})", one.kind, e.field(), e.what()));
    }
  };
  Job probe;
  probe.body = spec;
  probe.body_sweep = axes;
  for (const BodyVariant& v : BodyVariants(probe)) {
    std::string where;
    for (const auto& [k, x] : v.values) where += fmt::format("{} {} = {}", where.empty() ? " (for" : ",", k, x);
    validate(v.spec, where.empty() ? "" : where + ")");
  }
}

}  // namespace

const std::vector<std::string>& SweepableBodyKeys() {
  static const std::vector<std::string> keys{"half_angle_deg", "length", "nose_radius_ratio", "nose_length", "diameter",
                                             "cylinder_length", "nose_deflection_deg", "hinge_x", "nose_radius"};
  return keys;
}

const std::vector<std::string>& SweepableFlightKeys() {
  static const std::vector<std::string> keys{"reynolds_number", "altitude_m"};
  return keys;
}

const std::vector<std::string>& SweptParameterKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = SweepableBodyKeys();
    k.insert(k.end(), SweepableFlightKeys().begin(), SweepableFlightKeys().end());
    return k;
  }();
  return keys;
}

bool IsFlightKey(const std::string& key) {
  const auto& f = SweepableFlightKeys();
  return std::find(f.begin(), f.end(), key) != f.end();
}

std::string SweptColumn(const std::string& key) { return (IsFlightKey(key) ? "flight_" : "body_") + key; }

std::vector<BodyVariant> BodyVariants(const Job& job) {
  std::vector<BodyVariant> out{{job.body, {}, job.flow.flight, std::nullopt}};
  auto sweep = [&](const BodySweepAxis& axis) {
    std::vector<BodyVariant> next;
    for (const BodyVariant& v : out)
      for (double x : axis.values) {
        BodyVariant w = v;
        if (axis.key == "reynolds_number")
          w.flight.reynolds_number = x;
        else if (axis.key == "altitude_m")
          w.flight.altitude_m = x;
        else
          BodyField(w.spec, axis.key) = x;
        w.values.emplace_back(axis.key, x);
        next.push_back(std::move(w));
      }
    out = std::move(next);
  };
  for (const BodySweepAxis& axis : job.body_sweep) sweep(axis);
  for (const BodySweepAxis& axis : job.flight_sweep) sweep(axis);
  const std::string& key = job.flow.case_flight_key;
  if (key.empty()) return out;
  // [[case]] tables with their own flight condition: one variant per value, with its cases.
  std::vector<double> values;
  for (const ExplicitCase& c : job.flow.cases) {
    const double v = key == "altitude_m" ? *c.altitude_m : *c.reynolds_number;
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  std::vector<BodyVariant> next;
  for (const BodyVariant& v : out)
    for (double x : values) {
      BodyVariant w = v;
      (key == "altitude_m" ? w.flight.altitude_m : w.flight.reynolds_number) = x;
      w.values.emplace_back(key, x);
      w.cases.emplace();
      for (const ExplicitCase& c : job.flow.cases)
        if ((key == "altitude_m" ? *c.altitude_m : *c.reynolds_number) == x) w.cases->push_back(c);
      next.push_back(std::move(w));
    }
  return next;
}

const std::vector<std::string>& KnownModels() {
  static const std::vector<std::string> models{"linear", "unified", "cone-exact", "cone-linear"};
  return models;
}

const std::vector<std::string>& KnownPressureRules() {
  static const std::vector<std::string> rules{"isentropic", "second-order", "slender-body", "linear"};
  return rules;
}

bool IsConeModel(const std::string& model) { return model.rfind("cone-", 0) == 0; }

void FlowSpec::GroupCases() {
  mach.clear();
  k.clear();
  for (const ExplicitCase& c : cases) {
    if (std::find(mach.begin(), mach.end(), c.mach) == mach.end()) mach.push_back(c.mach);
    if (std::find(k.begin(), k.end(), c.k) == k.end()) k.push_back(c.k);
  }
}

std::vector<std::pair<double, double>> FlowSpec::AnglesOf(double mach_value, double k_value) const {
  std::vector<std::pair<double, double>> out;
  if (cases.empty()) {
    for (double a : alpha_deg)
      for (double b : beta_deg) out.emplace_back(a, b);
    return out;
  }
  for (const ExplicitCase& c : cases)
    if (c.mach == mach_value && c.k == k_value) out.emplace_back(c.alpha_deg, c.beta_deg);
  return out;
}

namespace {

// The flight condition: reynolds_number and altitude_m accept a sweep (a list or range: every
// value is a run of the whole [flow] of its own), the other keys one value each.
void ParseFlight(const Reader& r, const toml::table& flow, bool panel_model, const std::string& case_key,
                 const toml::array* cases, FlightSpec& f, std::vector<BodySweepAxis>& sweeps) {
  auto number = [&](const char* key, std::optional<double>& dst, double lo, double hi, const char* rule) {
    const auto* n = flow.get(key);
    if (!n) return;
    const bool sweepable = IsFlightKey(key);
    if (!sweepable && (n->is_array() || n->is_table()))
      r.Fail(n->source(), fmt::format("'{}' takes one value (only reynolds_number and altitude_m sweep)", key));
    const std::vector<double> values = sweepable ? r.Sweep(*n, key) : std::vector<double>{r.Number(*n, key)};
    for (double v : values)
      if (!(v >= lo && v <= hi)) r.Fail(n->source(), fmt::format("'{}' = {}: {}", key, v, rule));
    dst = values.front();
    if (values.size() > 1) sweeps.push_back({key, values});
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  number("reynolds_number", f.reynolds_number, engine::kMinBoundaryLayerReynolds, 1e12,
         "must be in [1e3, 1e12]: boundary-layer theory needs a thin layer");
  number("altitude_m", f.altitude_m, 0, engine::kAtmosphereTopM, "the 1976 standard atmosphere covers 0 to 86000 m");
  number("reference_length_m", f.reference_length_m, 1e-300, 1e5, "must be > 0 and at most 1e5 (metres)");
  number("temperature_k", f.temperature_k, 1, 1e4, "must be in [1, 10000] K");
  std::optional<double> wall;
  number("wall_temperature_ratio", wall, 1e-3, 10, "T_wall / T_adiabatic must be in [0.001, 10]");
  if (wall) f.wall_temperature_ratio = *wall;
  if (const auto* n = flow.get("transition")) {
    if (auto s = n->value<std::string>()) {
      if (*s != "turbulent" && *s != "laminar")
        r.Fail(n->source(), "'transition' must be \"turbulent\", \"laminar\" or a transition Reynolds number");
      f.transition = *s;
    } else {
      std::optional<double> re;
      number("transition", re, 1, kInf, "a transition Reynolds number must be >= 1");
      f.transition = "reynolds";
      f.transition_reynolds = *re;
    }
  }
  const auto* first = flow.get("reynolds_number");
  const auto* alt = flow.get("altitude_m");
  if (first && alt) r.Fail(alt->source(), "give 'reynolds_number' or 'altitude_m', not both");
  if (!case_key.empty()) {  // the [[case]] tables' own flight condition
    if (const auto* n = first ? first : alt)
      r.Fail(n->source(),
             "the [[case]] tables give their own flight condition: leave 'reynolds_number' and "
             "'altitude_m' out of [flow]");
    if (case_key == "altitude_m" && !f.reference_length_m)
      r.Fail(cases->source(),
             "[[case]] 'altitude_m' needs [flow] 'reference_length_m' (the reference length in metres)");
    if (case_key == "altitude_m" && f.temperature_k)
      r.Fail(flow.get("temperature_k")->source(),
             "'temperature_k' comes from the standard atmosphere with 'altitude_m'");
    if (!panel_model) r.Fail(cases->source(), "the cone models are inviscid: skin friction needs a panel model");
    return;
  }
  if (alt && !f.reference_length_m)
    r.Fail(alt->source(),
           "'altitude_m' needs 'reference_length_m' (the reference length in metres) for the "
           "Reynolds number");
  if (alt && f.temperature_k)
    r.Fail(flow.get("temperature_k")->source(), "'temperature_k' comes from the standard atmosphere with 'altitude_m'");
  if (!f.Viscous())
    for (const char* key : {"reference_length_m", "temperature_k", "wall_temperature_ratio", "transition"})
      if (const auto* n = flow.get(key))
        r.Fail(n->source(),
               fmt::format("'{}' describes a flight condition: give 'reynolds_number' or 'altitude_m' too", key));
  if (f.Viscous() && !panel_model)
    r.Fail((first ? first : alt)->source(), "the cone models are inviscid: skin friction needs a panel model");
}

// [[surface]] tables (docs/lifting-surfaces.md). What the first step of the lifting-surface
// method computes (isolated and coplanar surfaces; rigid pitch and plunge) is checked here too, so
// a job it cannot run fails before any work with the key's line.
void ParseSurfaces(const Reader& r, const toml::table& root, JobPurpose purpose, Job& job) {
  const toml::array* tables = root["surface"].as_array();
  const toml::node* kind = root["body"]["kind"].node();
  if (!tables) {
    if (job.body.kind == "none") r.Fail(kind->source(), "[body] kind = \"none\" needs [[surface]] tables");
    return;
  }
  static const std::vector<std::string> known{"name",      "root_chord",       "tip_chord",       "span",
                                              "sweep_deg", "x_root_le",        "root_offset",     "count",
                                              "roll_deg",  "airfoil",          "thickness_ratio", "deflection_deg",
                                              "hinge_x",   "chordwise_panels", "spanwise_panels", "deflection_mode"};
  for (const toml::node& e : *tables) {
    const toml::table& t = *e.as_table();
    SurfaceSpec s;
    s.location = fmt::format("{}:{}:{}", job.path, t.source().begin.line, t.source().begin.column);
    for (const auto& [key, _] : t)
      if (std::find(known.begin(), known.end(), std::string(key.str())) == known.end())
        r.Fail(key.source(), fmt::format("unknown key '{}' in [[surface]]; did you mean '{}'?",
                                         Shown(std::string(key.str())), Nearest(std::string(key.str()), known)));
    auto number = [&](const char* key, double lo, double hi, const char* rule) -> std::optional<double> {
      const auto* n = t.get(key);
      if (!n) return std::nullopt;
      const double v = r.Number(*n, key);
      if (!(v >= lo && v <= hi)) r.Fail(n->source(), fmt::format("'{}' = {}: {}", key, v, rule));
      return v;
    };
    auto integer = [&](const char* key, int lo, int hi, int& dst) {
      if (const auto* n = t.get(key)) {
        const auto v = n->is_integer() ? n->value<int64_t>() : std::nullopt;
        if (!v || *v < lo || *v > hi)
          r.Fail(n->source(), fmt::format("'{}' must be an integer in [{}, {}]", key, lo, hi));
        dst = static_cast<int>(*v);
      }
    };
    constexpr double kBig = 1e6;
    if (const auto* n = t.get("name")) {
      const auto v = n->value<std::string>();
      if (!v || v->empty()) r.Fail(n->source(), "'name' must be a non-empty string");
      s.name = *v;
    } else {
      s.name = fmt::format("surface_{}", job.surfaces.size() + 1);
    }
    for (const SurfaceSpec& other : job.surfaces)
      if (other.name == s.name) r.Fail(t.source(), fmt::format("surface name '{}' given twice", s.name));
    for (const char* key : {"root_chord", "span"})
      if (!t.get(key)) r.Fail(t.source(), fmt::format("a [[surface]] needs '{}'", key));
    s.root_chord = *number("root_chord", 1e-9, kBig, "must lie in [1e-9, 1e6]");
    s.span = *number("span", 1e-9, kBig, "must lie in [1e-9, 1e6]");
    s.tip_chord = number("tip_chord", 0, kBig, "must lie in [0, 1e6]").value_or(s.root_chord);
    s.sweep_deg = number("sweep_deg", -80, 80, "the leading-edge sweep must lie in [-80, 80] deg");
    s.x_root_le = number("x_root_le", -kBig, kBig, "must lie in [-1e6, 1e6]").value_or(0.0);
    s.root_offset_given = t.get("root_offset") != nullptr;
    s.root_offset = number("root_offset", 0, kBig, "must lie in [0, 1e6]").value_or(0.0);
    s.roll_deg = number("roll_deg", -360, 360, "must lie in [-360, 360] deg").value_or(0.0);
    s.deflection_deg =
        number("deflection_deg", -30, 30, "an all-moving deflection must lie in [-30, 30] deg").value_or(0.0);
    s.hinge_x = number("hinge_x", -kBig, kBig, "must lie in [-1e6, 1e6]");
    if (const auto* n = t.get("deflection_mode")) {
      const auto v = n->value<std::string>();
      if (!v || (*v != "roll" && *v != "pitch"))
        r.Fail(n->source(), "'deflection_mode' must be \"roll\" (the surfaces oppositely) or \"pitch\" (alike)");
      s.deflection_mode = v.value_or("roll");
    }
    integer("count", 1, 8, s.count);
    if (t.get("deflection_mode") && s.count != 2)
      r.Fail(t.get("deflection_mode")->source(), "'deflection_mode' applies to a pair of surfaces (count = 2)");
    // The panel count bounds the dense diaphragm system (engine kMaxDiaphragmQuads).
    integer("chordwise_panels", 1, 64, s.chordwise_panels);
    integer("spanwise_panels", 1, 64, s.spanwise_panels);
    if (const auto* n = t.get("airfoil")) {
      const auto v = n->value<std::string>();
      if (!v || (*v != "flat" && *v != "double-wedge" && *v != "biconvex"))
        r.Fail(n->source(), "'airfoil' must be \"flat\", \"double-wedge\" or \"biconvex\"");
      s.airfoil = *v;
    }
    s.thickness_ratio = number("thickness_ratio", 0, 0.3, "must lie in [0, 0.3]").value_or(0.0);
    // Both edges' sweeps within the bound of sweep_deg: beyond it the strips' panels are slivers
    // thousands of chords long (tip_chord = 1e4 on a unit span used to overflow the stack).
    {
      const double tan_le = s.TanSweep(), tan_te = tan_le - (s.root_chord - s.tip_chord) / s.span;
      const double le = std::atan(tan_le) * 180 / std::numbers::pi, te = std::atan(tan_te) * 180 / std::numbers::pi;
      const auto* at_chord = t.get("tip_chord") ? t.get("tip_chord") : t.get("span");
      const auto* at_sweep = t.get("sweep_deg") ? t.get("sweep_deg") : at_chord;
      constexpr double kSweepBound = 80.01;  // sweep_deg's 80, with room for chords rounded to it
      const double aspect = s.span / std::max(s.root_chord, s.tip_chord);
      if (aspect < 1e-4 || aspect > 1e4)
        r.Fail(t.get("span")->source(),
               fmt::format("span / the longer chord = {:.3g}, outside [1e-4, 1e4]: the strips' panels would be "
                           "slivers no double-precision integral resolves",
                           aspect));
      if (!s.sweep_deg && std::abs(le) > kSweepBound)
        r.Fail(at_chord->source(),
               fmt::format("with no sweep_deg the trailing edge is straight across, so the leading edge is swept "
                           "atan((root_chord - tip_chord) / span) = {:.2f} deg, outside [-80, 80]: give sweep_deg or "
                           "other chords",
                           le));
      else if (std::abs(te) > kSweepBound)
        r.Fail(at_sweep->source(),
               fmt::format("the trailing edge is swept atan(tan(sweep) - (root_chord - tip_chord) / span) = {:.2f} "
                           "deg, outside [-80, 80]: change sweep_deg, the chords or the span",
                           te));
    }
    // What the method does not do yet: refused with the reason, never run approximately.
    const toml::source_region& at = t.source();
    if (purpose == JobPurpose::kRun) {
      // Fins on a body: pairs and cruciforms of fins, by slender-body interference
      // (docs/lifting-surfaces.md, "Fins on a body").
      const bool on_body = job.body.kind != "none";
      if (on_body && IsConeModel(job.method.model))
        r.Fail(at, fmt::format("[[surface]] needs a panel model (\"unified\" or \"linear\"), not model = \"{}\"",
                               job.method.model));
      if (on_body && s.count != 2 && s.count != 4)
        r.Fail(t.get("count") ? t.get("count")->source() : at,
               fmt::format("count = {} on a body is not built yet: fins on a body come in pairs (count = 2) or "
                           "cruciforms (count = 4), whose interference slender-body theory gives",
                           s.count));
      // Several tables: one behind another in a plane (tandem surfaces), in one plane or in two
      // perpendicular ones whose lifting flows leave each other alone (docs/lifting-surfaces.md,
      // "Tables in two planes").
      if (!job.surfaces.empty()) {
        std::vector<SurfaceSpec> all = job.surfaces;
        all.push_back(s);
        const std::vector<PlaneOfTables> planes = SurfacePlanes(all);
        const int self = static_cast<int>(all.size()) - 1;
        for (const PlaneOfTables& plane : planes) {
          const auto j = std::find(plane.tables.begin(), plane.tables.end(), self) - plane.tables.begin();
          if (j == static_cast<std::ptrdiff_t>(plane.tables.size())) continue;
          const SurfaceSpec& first = all[plane.tables.front()];
          const double turned = std::remainder(s.roll_deg + 90.0 * plane.second[j] - plane.roll_deg, 360.0);
          if ((s.count == 1) != (first.count == 1))
            r.Fail(at, fmt::format("a single surface (count = 1) and a pair or cruciform in one plane are not built "
                                   "yet: tandem tables in a plane have the same count ('{}' has count {})",
                                   first.name, first.count));
          if (std::abs(turned) > 1e-9)
            r.Fail(t.get("roll_deg") ? t.get("roll_deg")->source() : at,
                   fmt::format("this table lies in the plane of '{}' turned {:g} deg the other way: give it "
                               "roll_deg = {:g} (its surfaces named the same way round)",
                               first.name, turned, s.roll_deg - turned));
        }
        if (planes.size() > 2)
          r.Fail(at,
                 "surfaces in more than two planes are not built yet (their lifting flows interact: the "
                 "non-planar problem); tables lie in one plane or in two perpendicular ones");
        if (planes.size() == 2) {
          if (std::abs(std::remainder(planes[1].roll_deg - planes[0].roll_deg, 180.0)) < 90 - 1e-9)
            r.Fail(at, fmt::format("surfaces in two planes {:g} deg apart are not built yet: only perpendicular "
                                   "planes leave each other's lifting flow alone",
                                   std::abs(std::remainder(planes[1].roll_deg - planes[0].roll_deg, 180.0))));
          for (const SurfaceSpec& u : all)
            if (u.count == 1)
              r.Fail(at, fmt::format("a single surface ('{}', count = 1) with tables in another plane is not built "
                                     "yet: its flow is not symmetric about the other plane",
                                     u.name));
        }
      }
      if (!on_body && (s.count == 3 || s.count > 4))
        r.Fail(t.get("count")->source(),
               fmt::format("count = {} (surfaces in several planes) is not built yet without a body: count = 1 (one "
                           "surface), 2 (a planar wing) or 4 (a cruciform)",
                           s.count));
      // A cruciform is two perpendicular planar wings, uncoupled only while each one's flow is
      // symmetric about the other's plane (docs/lifting-surfaces.md, "Cruciform").
      if (!on_body && s.count == 4 && s.root_offset > 0)
        r.Fail(t.get("root_offset")->source(),
               "root_offset > 0 with count = 4 leaves a gap that only a body fills: not built yet");
      if (s.count == 4 && s.deflection_deg != 0)
        r.Fail(t.get("deflection_deg")->source(),
               "deflected fins of a cruciform are not built yet (equal deflections roll it, which couples its two "
               "planes)");
      if (!on_body && s.count == 2 && s.root_offset > 0)
        r.Fail(t.get("root_offset")->source(),
               "root_offset > 0 with count = 2 leaves a gap that only a body fills: not built yet");
      if ((s.airfoil == "flat") != (s.thickness_ratio == 0))
        r.Fail(t.get("airfoil") ? t.get("airfoil")->source() : t.get("thickness_ratio")->source(),
               s.airfoil == "flat" ? "thickness_ratio > 0 needs a section: airfoil = \"double-wedge\" or \"biconvex\""
                                   : fmt::format("airfoil = \"{}\" needs thickness_ratio > 0", s.airfoil));
    }
    if (purpose == JobPurpose::kRun)
      for (std::size_t k = 0; k < job.surfaces.size(); ++k) {
        const std::vector<PlaneOfTables> planes = SurfacePlanes({job.surfaces[k], s});
        if (std::none_of(planes.begin(), planes.end(), [](const PlaneOfTables& p) { return p.tables.size() == 2; }))
          continue;  // no plane in common
        try {
          engine::CheckPlanformsApart(std::vector<engine::Planform>{PlanformOf(job.surfaces[k]), PlanformOf(s)});
        } catch (const engine::InputError&) {
          r.Fail(at, fmt::format("[[surface]] '{}' overlaps '{}' in their plane: tandem surfaces lie one behind "
                                 "another",
                                 s.name, job.surfaces[k].name));
        }
      }
    job.surfaces.push_back(s);
  }
  if (purpose != JobPurpose::kRun) return;
  // Motions whose flows couple what is solved apart: roll and modes.
  auto refuse_roll_and_modes = [&](const std::string& roll, const std::string& modes) {
    if (std::find(job.motion.rigid.begin(), job.motion.rigid.end(), "roll") != job.motion.rigid.end())
      r.Fail(root["motion"]["rigid"].node()->source(), roll + ": pitch, plunge, yaw and side");
    if (!job.motion.modes.empty())
      r.Fail(root["motion"]["modes"].node()->source(), modes + ": rigid pitch, plunge, yaw and side");
  };
  if (job.body.kind != "none" && !job.surfaces.empty() && job.Unsteady() && !job.motion.modes.empty())
    r.Fail(root["motion"]["modes"].node()->source(),
           "modes of a body with fins are not built yet: rigid pitch, plunge, yaw, side and roll");
  const bool two_planes = SurfacePlanes(job.surfaces).size() > 1;
  if (two_planes && job.Unsteady())
    refuse_roll_and_modes(
        "a rolling cruciform (or tables in two planes) is not built yet (its rolling flow couples "
        "its two planes)",
        "modes of a cruciform (or of tables in two planes) are not built yet (a mode's flow may "
        "couple its two planes)");
  if (two_planes)
    for (std::size_t k = 0; k < job.surfaces.size(); ++k)
      if (const SurfaceSpec& s = job.surfaces[k]; s.count == 2 && s.deflection_deg != 0 && s.deflection_mode != "pitch")
        r.Fail(root["surface"][k]["deflection_deg"].node()->source(),
               fmt::format("'{}' deflected oppositely (a roll control) with tables in another plane is not built yet: "
                           "its flow's sidewash reaches the other plane; deflection_mode = \"pitch\" deflects it alike",
                           s.name));
  if (job.body.kind == "none" && job.method.crossflow == "jorgensen")
    r.Fail(root["method"]["crossflow"].node()->source(),
           "crossflow = \"jorgensen\" is a body's (a circular cylinder's crossflow drag): lifting surfaces alone "
           "have no body; leave crossflow out for [body] kind = \"none\"");
  if (job.body.kind == "none" && job.method.displacement != "none")
    r.Fail(root["method"]["displacement"].node()->source(),
           "the boundary layer's displacement on lifting surfaces is not built yet (their skin friction is): "
           "leave displacement out for [body] kind = \"none\"");
}

}  // namespace

double SurfaceSpec::TanSweep() const {
  if (sweep_deg) return std::tan(*sweep_deg * std::numbers::pi / 180);
  return (root_chord - tip_chord) / span;  // the trailing edge straight across
}

engine::Planform PlanformOf(const SurfaceSpec& s) {
  const engine::TrapezoidPlanform t{s.root_chord, s.tip_chord, s.span, s.x_root_le, s.TanSweep()};
  if (s.count != 1) return engine::MirroredWing(t);
  engine::Planform p = engine::SingleSurface(t);
  for (auto& st : p.stations) st.y += s.root_offset;
  return p;
}

double SurfaceSpec::MeanAerodynamicChord() const {
  const double lambda = tip_chord / root_chord;
  return 2.0 / 3.0 * root_chord * (1 + lambda + lambda * lambda) / (1 + lambda);
}

std::vector<PlaneOfTables> SurfacePlanes(const std::vector<SurfaceSpec>& surfaces) {
  std::vector<PlaneOfTables> out;
  auto same_plane = [](double a, double b) {
    const double d = std::remainder(a - b, 180.0);
    return std::abs(d) < 1e-9;
  };
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const SurfaceSpec& s = surfaces[k];
    for (int w = 0; w < (s.count == 4 ? 2 : 1); ++w) {
      const double roll = s.roll_deg + 90.0 * w;
      auto it =
          std::find_if(out.begin(), out.end(), [&](const PlaneOfTables& p) { return same_plane(p.roll_deg, roll); });
      if (it == out.end()) it = out.insert(out.end(), PlaneOfTables{roll, {}, {}});
      it->tables.push_back(static_cast<int>(k));
      it->second.push_back(static_cast<char>(w));
    }
  }
  return out;
}

bool HasBodyPanels(const Job& job) { return !IsConeModel(job.method.model) && job.body.kind != "none"; }

Job ParseJobText(const std::string& text, const std::string& source_name, JobPurpose purpose) {
  Job job;
  job.path = source_name;
  job.text = text;
  const Reader r(source_name);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    r.Fail(e.source(), std::string(e.description()));
  }
  r.CheckKeys(root);

  const toml::table* body = root["body"].as_table();
  if (!body) throw JobError(fmt::format("{}: missing table [body]", source_name));
  ParseBody(r, *body, job.body, job.body_sweep);

  const toml::table* flow = root["flow"].as_table();
  const toml::array* explicit_cases = root["case"].as_array();
  if (!flow && !explicit_cases && purpose == JobPurpose::kGeometry) {
    ParseSurfaces(r, root, purpose, job);
    return job;
  }
  if (!flow && !explicit_cases) throw JobError(fmt::format("{}: missing table [flow] (or [[case]] tables)", source_name));
  static const toml::table kEmpty;
  if (!flow) flow = &kEmpty;
  // Panel models stop at kMaxPanelMach (see job.h); the cone models' exact theory goes further.
  const std::string model_named = root["method"]["model"].value_or(std::string("unified"));
  const bool panel_model = !IsConeModel(model_named);
  auto mach_ok = [&](double m) { return m > 1.0 && (!panel_model || m <= kMaxPanelMach); };
  const std::string mach_rule =
      panel_model ? fmt::format("Mach number must be > 1 and <= {:g} for a panel model (perfect-gas air; "
                                "coefficients are Mach-independent well before: use M = {:g})",
                                kMaxPanelMach, kMaxPanelMach)
                  : std::string("Mach number must be > 1");
  if (explicit_cases) {
    for (const char* key : {"mach", "alpha_deg", "beta_deg", "k"})
      if (const auto* n = flow->get(key))
        r.Fail(n->source(), fmt::format("[[case]] tables list the cases: '{}' cannot also be swept in [flow]", key));
    for (const auto& e : *explicit_cases) {
      const toml::table& t = *e.as_table();
      ExplicitCase c;
      bool has_mach = false;
      for (const auto& [key, node] : t) {
        const std::string k(key.str());
        const double v = r.Number(node, k);
        auto check = [&](bool ok, const char* what) {
          if (!ok) r.Fail(node.source(), fmt::format("'{}' = {}: {}", k, v, what));
        };
        if (k == "mach") {
          check(mach_ok(v), mach_rule.c_str());
          c.mach = v;
          has_mach = true;
          if (job.flow.mach_location.empty())
            job.flow.mach_location =
                fmt::format("{}:{}:{}", source_name, node.source().begin.line, node.source().begin.column);
        } else if (k == "alpha_deg" || k == "beta_deg") {
          check(std::abs(v) < 90.0, "|angle| must be < 90 deg");
          (k == "alpha_deg" ? c.alpha_deg : c.beta_deg) = v;
        } else if (k == "k") {
          check(v >= 0.0 && v <= 50.0, "reduced frequency must be in [0, 50]");
          c.k = v;
        } else if (k == "reynolds_number") {
          check(v >= engine::kMinBoundaryLayerReynolds && v <= 1e12,
                "must be in [1e3, 1e12]: boundary-layer theory needs a thin layer");
          c.reynolds_number = v;
        } else if (k == "altitude_m") {
          check(v >= 0 && v <= engine::kAtmosphereTopM, "the 1976 standard atmosphere covers 0 to 86000 m");
          c.altitude_m = v;
        } else {
          r.Fail(key.source(),
                 fmt::format("unknown key '{}' in [[case]]; did you mean '{}'?", Shown(k),
                             Nearest(k, {"mach", "alpha_deg", "beta_deg", "k", "reynolds_number", "altitude_m"})));
        }
      }
      if (!has_mach) r.Fail(t.source(), "a [[case]] needs 'mach'");
      if (c.reynolds_number && c.altitude_m)
        r.Fail(t.source(), "a [[case]] gives 'reynolds_number' or 'altitude_m', not both");
      // Every case gives the same flight key, or none does.
      const std::string key = c.reynolds_number ? "reynolds_number" : c.altitude_m ? "altitude_m" : "";
      if (job.flow.cases.empty())
        job.flow.case_flight_key = key;
      else if (key != job.flow.case_flight_key)
        r.Fail(t.source(), job.flow.case_flight_key.empty() && !key.empty()
                               ? fmt::format("'{}' is given in this [[case]] but not in the first: give it in "
                                             "every [[case]] or in none",
                                             key)
                               : fmt::format("give '{}' in every [[case]] or in none",
                                             job.flow.case_flight_key.empty() ? key : job.flow.case_flight_key));
      job.flow.cases.push_back(c);
    }
    if (job.flow.cases.empty()) r.Fail(explicit_cases->source(), "no [[case]] given");
    job.flow.GroupCases();
  } else if (const auto* n = flow->get("mach")) {
    job.flow.mach = r.Sweep(*n, "mach");
    job.flow.mach_location = fmt::format("{}:{}:{}", source_name, n->source().begin.line, n->source().begin.column);
    RequireAll(r, *n, job.flow.mach, "mach", mach_ok, mach_rule);
  } else {
    r.Fail(flow->source(), "[flow] needs 'mach'");
  }
  auto angles = [&](const char* key, std::vector<double>& dst) {
    if (const auto* n = flow->get(key)) {
      dst = r.Sweep(*n, key);
      RequireAll(r, *n, dst, key, [](double a) { return std::abs(a) < 90.0; }, "|angle| must be < 90 deg");
    }
  };
  angles("alpha_deg", job.flow.alpha_deg);
  angles("beta_deg", job.flow.beta_deg);
  if (const auto* n = flow->get("k")) {
    job.flow.k = r.Sweep(*n, "k");
    RequireAll(r, *n, job.flow.k, "k", [](double k) { return k >= 0.0 && k <= 50.0; },
               "reduced frequency must be in [0, 50]");
  }
  if (const auto* n = flow->get("gamma")) {
    job.flow.gamma = r.Number(*n, "gamma");
    if (!(job.flow.gamma > 1.0 && job.flow.gamma <= 5.0 / 3.0))
      r.Fail(n->source(), "'gamma' must lie in (1, 5/3] (an ideal gas; 5/3 is a monatomic one)");
  }
  ParseFlight(r, *flow, panel_model, job.flow.case_flight_key, explicit_cases, job.flow.flight, job.flight_sweep);

  if (const toml::table* ref = root["reference"].as_table()) {
    // The bounds of the geometry's lengths (1e-9 to 1e6, as the surfaces' keys): beyond them the
    // coefficients overflow or print hundreds of digits.
    auto number_or = [&](const char* key, const char* word, double lo, double hi, std::optional<double>& dst) {
      const auto* n = ref->get(key);
      if (!n) return;
      if (auto s = n->value<std::string>()) {
        if (*s != word) r.Fail(n->source(), fmt::format("'{}' must be a number or \"{}\"", key, word));
        return;
      }
      dst = r.Number(*n, key);
      if (!(*dst >= lo && *dst <= hi)) r.Fail(n->source(), fmt::format("'{}' must lie in [{:g}, {:g}]", key, lo, hi));
    };
    number_or("area", "base", 1e-18, 1e12, job.reference.area);
    number_or("length", "body", 1e-9, 1e6, job.reference.length);
    if (const auto* n = ref->get("moment_center")) {
      job.reference.moment_center = Triple(r, *n, "moment_center");
      for (double c : job.reference.moment_center)
        if (!(std::abs(c) <= 1e12)) r.Fail(n->source(), "'moment_center' must lie within +-1e12 in each coordinate");
    }
  }

  if (const toml::table* method = root["method"].as_table()) {
    auto choice = [&](const char* key, const std::vector<std::string>& known, std::string& dst) {
      const auto* n = method->get(key);
      if (!n) return;
      const auto v = n->value<std::string>();
      if (!v || std::find(known.begin(), known.end(), *v) == known.end())
        r.Fail(n->source(), fmt::format("unknown {}; available: \"{}\"", key, fmt::join(known, "\", \"")));
      dst = *v;
    };
    choice("model", KnownModels(), job.method.model);
    choice("pressure", KnownPressureRules(), job.method.pressure);
    if (const auto* n = method->get("base_pressure")) {
      if (const auto v = n->value<std::string>()) {
        if (*v == "none") job.method.base_pressure = BasePressure::kNone;
        else if (*v == "vacuum") job.method.base_pressure = BasePressure::kVacuum;
        else if (*v == "correlation")
          job.method.base_pressure = BasePressure::kCorrelation;
        else if (*v == "auto")
          job.method.base_pressure = BasePressure::kAuto;
        else
          r.Fail(n->source(),
                 "'base_pressure' must be \"auto\", \"none\", \"vacuum\", \"correlation\" or a pressure coefficient");
      } else {
        job.method.base_pressure = BasePressure::kValue;
        job.method.base_cp = r.Number(*n, "base_pressure");
        // Above M = 1 a base's Cp lies between the vacuum limit -2/(γM²) > -2 and stagnation (< 2).
        if (!(std::abs(job.method.base_cp) < 2))
          r.Fail(n->source(), fmt::format("'base_pressure' = {}: a base's pressure coefficient lies in (-2, 2)",
                                          job.method.base_cp));
      }
    }
    if (const auto* n = method->get("harmonic_tolerance")) {
      job.method.harmonic_tolerance = r.Number(*n, "harmonic_tolerance");
      if (!(job.method.harmonic_tolerance > 0 && job.method.harmonic_tolerance < 1))
        r.Fail(n->source(), "'harmonic_tolerance' must be in (0, 1)");
    }
    if (const auto* n = method->get("harmonic_max_level")) {
      const auto v = n->value<std::int64_t>();
      if (!v || *v < 0 || *v > 8) r.Fail(n->source(), "'harmonic_max_level' must be an integer in [0, 8]");
      job.method.harmonic_max_level = static_cast<int>(*v);
    }
    if (const auto* n = method->get("equivalent_mach")) {
      if (const auto v = n->value<std::string>()) {
        if (*v != "local" && *v != "shock" && *v != "surface")
          r.Fail(n->source(), "'equivalent_mach' must be \"local\", \"shock\", \"surface\" or a Mach number > 1");
        job.method.equivalent_mach = *v;
      } else {
        job.method.equivalent_mach_value = r.Number(*n, "equivalent_mach");
        if (!(job.method.equivalent_mach_value > 1))
          r.Fail(n->source(), "'equivalent_mach' must be \"local\", \"shock\", \"surface\" or a Mach number > 1");
        job.method.equivalent_mach = "value";
      }
    }
    choice("k_mapping", {"equivalent", "physical"}, job.method.k_mapping);
    choice("steady_euler", {"auto", "shock-expansion", "cone"}, job.method.steady_euler);
    choice("influence_mach", {"auto", "source", "receiver", "mixed"}, job.method.influence_mach);
    choice("boundary_condition", {"tangency", "mass-flux", "radial"}, job.method.boundary_condition);
    choice("blunt_faces", {"modified-newtonian", "newtonian", "none"}, job.method.blunt_faces);
    choice("spherical_cap", {"newtonian", "unified"}, job.method.spherical_cap);
    choice("displacement", {"none", "effective-body"}, job.method.displacement);
    choice("crossflow", {"auto", "jorgensen", "none"}, job.method.crossflow);
    if (const auto* n = method->get("compressibility_axis")) {
      if (n->is_array()) {
        job.method.compressibility_direction = Triple(r, *n, "compressibility_axis");
        const auto& d = job.method.compressibility_direction;
        if (!(d[0] > 0)) r.Fail(n->source(), "'compressibility_axis' as a direction needs a downstream x component > 0");
        if (job.body.half_body && d[1] != 0)
          r.Fail(n->source(), "'compressibility_axis' must lie in the plane y = 0 on a half body (symmetry = \"half\")");
        job.method.compressibility_axis = "vector";
      } else {
        choice("compressibility_axis", {"auto", "body", "nose", "wind"}, job.method.compressibility_axis);
      }
    }
    if (const auto* n = method->get("max_memory_gb")) {
      job.method.max_memory_gb = r.Number(*n, "max_memory_gb");
      if (!(job.method.max_memory_gb > 0)) r.Fail(n->source(), "'max_memory_gb' must be > 0");
    }
    if (const auto* n = method->get("rotationality")) {
      if (!n->is_boolean()) r.Fail(n->source(), "'rotationality' must be true or false");
      job.method.rotationality = *n->value<bool>();
    }
    if (const auto* n = method->get("planar_quads")) {
      if (!n->is_boolean()) r.Fail(n->source(), "'planar_quads' must be true or false");
      job.method.planar_quads = *n->value<bool>();
    }
    if (const auto* n = method->get("min_cone_angle_deg")) {
      job.method.min_cone_angle_deg = r.Number(*n, "min_cone_angle_deg");
      if (!(job.method.min_cone_angle_deg >= 0 && job.method.min_cone_angle_deg < 45))
        r.Fail(n->source(), "'min_cone_angle_deg' must be in [0, 45)");
    }
    if (job.method.model != "unified")
      for (const char* key : {"equivalent_mach", "k_mapping", "rotationality", "min_cone_angle_deg", "steady_euler", "influence_mach"})
        if (const auto* n = method->get(key))
          r.Fail(n->source(), fmt::format("'{}' applies to model = \"unified\" only", key));
  }
  if (const toml::table* motion = root["motion"].as_table()) {
    job.motion.present = true;
    if (const auto* n = motion->get("pivot")) job.motion.pivot = r.Number(*n, "pivot");
    if (const auto* n = motion->get("rigid")) {
      const toml::array* arr = n->as_array();
      if (!arr) r.Fail(n->source(), "'rigid' must be a list of \"pitch\", \"plunge\", \"yaw\", \"side\", \"roll\"");
      job.motion.rigid.clear();
      for (const auto& e : *arr) {
        const auto v = e.value<std::string>();
        const std::vector<std::string>& known = engine::RigidMotionNames();
        if (!v || std::find(known.begin(), known.end(), *v) == known.end())
          r.Fail(e.source(), "rigid motions are \"pitch\", \"plunge\", \"yaw\", \"side\" and \"roll\"");
        if (std::find(job.motion.rigid.begin(), job.motion.rigid.end(), *v) != job.motion.rigid.end())
          r.Fail(e.source(), fmt::format("motion '{}' listed twice", *v));
        job.motion.rigid.push_back(*v);
      }
    }
    if (const auto* n = motion->get("modes")) {
      const toml::array* arr = n->as_array();
      if (!arr) r.Fail(n->source(), "'modes' must be a list of { name = \"...\", file = \"...\" }");
      for (const auto& e : *arr) {
        const toml::table* t = e.as_table();
        const auto name = t ? t->get_as<std::string>("name") : nullptr;
        const auto file = t ? t->get_as<std::string>("file") : nullptr;
        if (!name || !file) r.Fail(e.source(), "a mode needs name = \"...\" and file = \"...\"");
        if (name->get().empty()) r.Fail(name->source(), "a mode's name must not be empty (it names its GAF row)");
        for (const auto& [key, _] : *t)
          if (key.str() != "name" && key.str() != "file" && key.str() != "grids")
            r.Fail(key.source(),
                   fmt::format("unknown key '{}' in a mode (name, file, grids)", Shown(std::string(key.str()))));
        const std::filesystem::path path(name ? file->get() : std::string());
        ModeSpec m{name->get(), (path.is_relative() ? r.folder() / path : path).string(), ""};
        if (!std::filesystem::exists(m.file)) r.Fail(file->source(), fmt::format("mode file '{}' not found", m.file));
        if (const auto* g = t->get("grids")) {
          const auto v = g->value<std::string>();
          if (!v || v->empty()) r.Fail(g->source(), "'grids' must be the path of a Nastran bulk-data file");
          if (job.body.kind != "none")
            r.Fail(g->source(),
                   "'grids' gives a lifting surface's structural points: a body's mode is given at "
                   "its mesh vertices");
          const std::filesystem::path gp(*v);
          m.grids = (gp.is_relative() ? r.folder() / gp : gp).string();
          if (!std::filesystem::exists(m.grids)) r.Fail(g->source(), fmt::format("grids file '{}' not found", m.grids));
        }
        for (const auto& other : job.motion.modes)
          if (other.name == m.name) r.Fail(name->source(), fmt::format("mode '{}' given twice", m.name));
        for (const auto& rigid : job.motion.rigid)
          if (rigid == m.name) r.Fail(name->source(), fmt::format("mode name '{}' is a rigid motion's", m.name));
        job.motion.modes.push_back(m);
      }
    }
    if (const auto* n = motion->get("rate_normalization")) {
      const auto v = n->value<std::string>();
      if (!v || (*v != "qL/V" && *v != "qL/2V"))
        r.Fail(n->source(), "'rate_normalization' must be \"qL/V\" or \"qL/2V\"");
      job.motion.rate_normalization = *v;
      job.motion.rate_factor = *v == "qL/2V" ? 2.0 : 1.0;
    }
    if (job.motion.rigid.empty() && job.motion.modes.empty())
      r.Fail(motion->source(), "[motion] lists no motion (rigid or modes)");
  }
  const bool some_k = std::any_of(job.flow.k.begin(), job.flow.k.end(), [](double k) { return k > 0; });
  job.harmonic = job.motion.present || some_k;
  // A mode's generalized forces are a harmonic motion's: at k = 0 alone they would be dropped.
  if (purpose == JobPurpose::kRun && !job.motion.modes.empty() && !some_k)
    r.Fail(root["motion"]["modes"].node()->source(),
           "modes give the generalized forces of a harmonic motion, and every k of this job is 0 (k = 0 rows carry "
           "only the rigid motions' k -> 0 derivatives): give some k > 0 in [flow] or [[case]]");
  if (purpose == JobPurpose::kRun && job.Unsteady() && IsConeModel(job.method.model)) {
    const toml::node* where = root["flow"]["k"].node();
    if (!where) where = root["motion"].node();
    if (!where) where = root["case"].node();  // k > 0 in a [[case]] table
    r.Fail(where->source(),
           fmt::format("model '{}' is steady: k > 0 and [motion] need a panel model (\"linear\")", job.method.model));
  }
  const std::string& axis = job.method.compressibility_axis;
  if (purpose == JobPurpose::kRun && job.Unsteady() && axis != "body" && axis != "auto")
    r.Fail(root["method"]["compressibility_axis"].node()->source(),
           "a compressibility axis other than \"body\" is steady only (k > 0 and [motion] need \"body\")");
  if (job.method.crossflow == "jorgensen" && IsConeModel(job.method.model))
    r.Fail(root["method"]["crossflow"].node()->source(),
           fmt::format("crossflow = \"jorgensen\" needs a panel model: model '{}' is the inviscid cone theory",
                       job.method.model));
  if (job.method.displacement != "none" && !job.flow.flight.Viscous() && job.flow.case_flight_key.empty())
    r.Fail(root["method"]["displacement"].node()->source(),
           fmt::format("displacement = \"{}\" needs a flight condition ([flow] or [[case]] reynolds_number or "
                       "altitude_m): "
                       "the boundary layer's thickness depends on it",
                       job.method.displacement));
  if (purpose == JobPurpose::kRun && job.Unsteady() && job.method.boundary_condition == "mass-flux")
    r.Fail(root["method"]["boundary_condition"].node()->source(),
           "boundary_condition = \"mass-flux\" is steady only (the harmonic method would need the unsteady density "
           "term): use \"tangency\" or \"radial\" with k > 0 or [motion]");
  if ((job.method.influence_mach == "receiver" || job.method.influence_mach == "mixed") &&
      job.method.equivalent_mach != "local")
    r.Fail(root["method"]["influence_mach"].node()->source(),
           "influence_mach applies to equivalent_mach = \"local\" only (one Mach number has no choice)");
  if (const toml::table* output = root["output"].as_table()) {
    if (const auto* n = output->get("cp")) {
      const auto v = n->value<std::string>();
      if (!v || v->empty()) r.Fail(n->source(), "'cp' must be a file name (.vtp)");
      job.output.cp_vtp = *v;
    }
    if (const auto* n = output->get("store_cp")) {
      const auto v = n->value<bool>();
      if (!v) r.Fail(n->source(), "'store_cp' must be true or false");
      job.output.store_cp = *v;
    }
  }
  ParseSurfaces(r, root, purpose, job);
  if (purpose == JobPurpose::kRun && IsConeModel(job.method.model) && job.body.kind != "cone") {
    const toml::node* where = root["method"]["model"].node();
    if (!where) where = root["body"]["kind"].node();
    r.Fail(where->source(), fmt::format("model '{}' needs [body] kind = \"cone\"; use model = \"linear\" "
                                        "for other bodies",
                                        job.method.model));
  }
  return job;
}

Job ParseJobFile(const std::string& path, JobPurpose purpose) {
  // A device (/dev/zero) or a folder would read forever or as empty text: only regular files,
  // and of a size a job can have.
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw JobError(fmt::format("{}: job file not found", path));
  if (!std::filesystem::is_regular_file(path, ec))
    throw JobError(fmt::format("{}: the job is not a regular file", path));
  if (std::filesystem::file_size(path, ec) > kMaxJobFileBytes)
    throw JobError(fmt::format("{}: the job file is larger than {} MiB", path, kMaxJobFileBytes >> 20));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JobError(fmt::format("{}: cannot open job file", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ParseJobText(ss.str(), path, purpose);
}

}  // namespace hypan::batch
