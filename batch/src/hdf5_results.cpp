#include "hypan/batch/hdf5_results.h"

#include "hypan/batch/job.h"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <complex>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unistd.h>

#include <fmt/format.h>

namespace hypan::batch {
namespace {

// An HDF5 identifier closed by the right function when it goes out of scope.
// A failed HDF5 call, with the system's reason where it is the disk (HDF5's own message names
// only the call).
[[noreturn]] void ThrowHdf5(const std::string& what) {
  const int e = errno;
  if (e == ENOSPC || e == EDQUOT || e == EFBIG)
    throw std::runtime_error(fmt::format("HDF5: {}: {}", what, std::strerror(e)));
  throw std::runtime_error("HDF5: " + what);
}

class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) ThrowHdf5(what);
  }
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void Check(herr_t status, const std::string& what) {
  if (status < 0) ThrowHdf5(what);
}

// Fixed-size rows, layout shared by the file and memory types (names are the contract).
constexpr std::size_t kBodyKeys = 11;  // SweptParameterKeys()

struct CaseRow {
  double mach, alpha_deg, beta_deg, k;
  char status[8];
  char message[kMessageChars];
  double CN, CA, CY, CL, CD, Cm, Cn, Cl, xcp, Ch;
  double body[kBodyKeys];  // swept [body] and flight parameters, as columns SweptColumn(key)
  double reference_area, reference_length;
  double CA_pressure, CA_friction, CA_base;
  double CN_crossflow, Cm_crossflow;
};
struct DerivativeRowH5 {
  double mach, k;
  char status[8];
  char message[kMessageChars];
  double CN_alpha, Cm_alpha, xcp;
  double body[kBodyKeys];
  double k_eval, CNq_plus_CNalphadot, Cmq_plus_Cmalphadot, CN_alphadot, Cm_alphadot, CN_q, Cm_q;
  double mach_equivalent, superinclination_margin, corrected_panels, clamped_panels;
  double CYr_minus_CYbetadot, Cnr_minus_Cnbetadot, Clr_minus_Clbetadot, CY_p, Cn_p, Cl_p;
  double CY_beta, Cn_beta, Cl_beta;
  char method[kMethodChars];  // the "auto" [method] options as resolved: "key=value; key=value"
};
// /motions: one row per (case, motion), `case` indexing /cases; /gaf: one row per (case, i, j).
constexpr std::size_t kNameChars = 64;
struct MotionRowH5 {
  std::int64_t case_index;
  char motion[kNameChars];
  double CN_re, CN_im, CA_re, CA_im, CY_re, CY_im, Cm_re, Cm_im, Cn_re, Cn_im, Cl_re, Cl_im, Ch_re, Ch_im;
};
struct GafRowH5 {
  std::int64_t case_index;
  char mode_i[kNameChars], mode_j[kNameChars];
  double re, im;
};
// /components: one row per (case, component) of the cases' per-component loads; Ch NaN where the
// component has no hinge line. /motion_components: one row per (case, motion, component) with a
// hinge moment per unit motion.
struct ComponentRowH5 {
  std::int64_t case_index;
  char component[kNameChars];
  double CN, CA, CY, Cm, Cn, Cl, Ch;
};
struct MotionComponentRowH5 {
  std::int64_t case_index;
  char motion[kNameChars], component[kNameChars];
  double Ch_re, Ch_im;
};

std::size_t BodyIndex(const std::string& key) {
  const auto& keys = SweptParameterKeys();
  return static_cast<std::size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
}

// The body columns of a file type: every sweepable key when reading, the swept ones when writing.
template <class Row>
void InsertBodyColumns(hid_t t, const std::vector<std::string>& keys) {
  for (const auto& k : keys)
    H5Tinsert(t, SweptColumn(k).c_str(), HOFFSET(Row, body) + BodyIndex(k) * sizeof(double), H5T_NATIVE_DOUBLE);
}

hid_t FixedString(std::size_t n) {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, n);
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  return t;
}

hid_t MotionType(bool with_hinge) {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(MotionRowH5));
  const Id sn(FixedString(kNameChars), H5Tclose, "string type");
  H5Tinsert(t, "case", HOFFSET(MotionRowH5, case_index), H5T_NATIVE_INT64);
  H5Tinsert(t, "motion", HOFFSET(MotionRowH5, motion), sn);
#define HYPAN_F(name) H5Tinsert(t, #name, HOFFSET(MotionRowH5, name), H5T_NATIVE_DOUBLE)
  HYPAN_F(CN_re), HYPAN_F(CN_im), HYPAN_F(CA_re), HYPAN_F(CA_im), HYPAN_F(CY_re), HYPAN_F(CY_im);
  HYPAN_F(Cm_re), HYPAN_F(Cm_im), HYPAN_F(Cn_re), HYPAN_F(Cn_im), HYPAN_F(Cl_re), HYPAN_F(Cl_im);
  if (with_hinge) HYPAN_F(Ch_re), HYPAN_F(Ch_im);
#undef HYPAN_F
  return t;
}
hid_t ComponentType(bool with_hinge) {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(ComponentRowH5));
  const Id sn(FixedString(kNameChars), H5Tclose, "string type");
  H5Tinsert(t, "case", HOFFSET(ComponentRowH5, case_index), H5T_NATIVE_INT64);
  H5Tinsert(t, "component", HOFFSET(ComponentRowH5, component), sn);
#define HYPAN_F(name) H5Tinsert(t, #name, HOFFSET(ComponentRowH5, name), H5T_NATIVE_DOUBLE)
  HYPAN_F(CN), HYPAN_F(CA), HYPAN_F(CY), HYPAN_F(Cm), HYPAN_F(Cn), HYPAN_F(Cl);
  if (with_hinge) HYPAN_F(Ch);
#undef HYPAN_F
  return t;
}
hid_t MotionComponentType() {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(MotionComponentRowH5));
  const Id sn(FixedString(kNameChars), H5Tclose, "string type");
  H5Tinsert(t, "case", HOFFSET(MotionComponentRowH5, case_index), H5T_NATIVE_INT64);
  H5Tinsert(t, "motion", HOFFSET(MotionComponentRowH5, motion), sn);
  H5Tinsert(t, "component", HOFFSET(MotionComponentRowH5, component), sn);
  H5Tinsert(t, "Ch_re", HOFFSET(MotionComponentRowH5, Ch_re), H5T_NATIVE_DOUBLE);
  H5Tinsert(t, "Ch_im", HOFFSET(MotionComponentRowH5, Ch_im), H5T_NATIVE_DOUBLE);
  return t;
}
hid_t GafType() {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(GafRowH5));
  const Id sn(FixedString(kNameChars), H5Tclose, "string type");
  H5Tinsert(t, "case", HOFFSET(GafRowH5, case_index), H5T_NATIVE_INT64);
  H5Tinsert(t, "mode_i", HOFFSET(GafRowH5, mode_i), sn);
  H5Tinsert(t, "mode_j", HOFFSET(GafRowH5, mode_j), sn);
  H5Tinsert(t, "re", HOFFSET(GafRowH5, re), H5T_NATIVE_DOUBLE);
  H5Tinsert(t, "im", HOFFSET(GafRowH5, im), H5T_NATIVE_DOUBLE);
  return t;
}

hid_t CaseType(bool with_hinge, const std::vector<std::string>& body_keys) {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(CaseRow));
  const Id s8(FixedString(8), H5Tclose, "string type"), sm(FixedString(kMessageChars), H5Tclose, "string type");
#define HYPAN_F(name) H5Tinsert(t, #name, HOFFSET(CaseRow, name), H5T_NATIVE_DOUBLE)
  HYPAN_F(mach), HYPAN_F(alpha_deg), HYPAN_F(beta_deg), HYPAN_F(k);
  H5Tinsert(t, "status", HOFFSET(CaseRow, status), s8);
  H5Tinsert(t, "message", HOFFSET(CaseRow, message), sm);
  HYPAN_F(CN), HYPAN_F(CA), HYPAN_F(CY), HYPAN_F(CL), HYPAN_F(CD), HYPAN_F(Cm), HYPAN_F(Cn), HYPAN_F(Cl), HYPAN_F(xcp);
  if (with_hinge) HYPAN_F(Ch);
  HYPAN_F(CA_pressure), HYPAN_F(CA_friction), HYPAN_F(CA_base);
  HYPAN_F(CN_crossflow), HYPAN_F(Cm_crossflow);
  if (!body_keys.empty()) {
    InsertBodyColumns<CaseRow>(t, body_keys);
    HYPAN_F(reference_area), HYPAN_F(reference_length);
  }
#undef HYPAN_F
  return t;
}

// The columns a derivatives table has beyond the static ones.
struct DerivativeColumns {
  bool dynamic = false, unified = false, choices = false, yaw = false, roll = false, sideslip = false;
};

hid_t DerivativeType(const std::vector<std::string>& body_keys, const DerivativeColumns& with) {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(DerivativeRowH5));
  const Id s8(FixedString(8), H5Tclose, "string type"), sm(FixedString(kMessageChars), H5Tclose, "string type");
#define HYPAN_F(name) H5Tinsert(t, #name, HOFFSET(DerivativeRowH5, name), H5T_NATIVE_DOUBLE)
  HYPAN_F(mach), HYPAN_F(k);
  H5Tinsert(t, "status", HOFFSET(DerivativeRowH5, status), s8);
  H5Tinsert(t, "message", HOFFSET(DerivativeRowH5, message), sm);
  HYPAN_F(CN_alpha), HYPAN_F(Cm_alpha), HYPAN_F(xcp);
  if (with.sideslip) HYPAN_F(CY_beta), HYPAN_F(Cn_beta), HYPAN_F(Cl_beta);
  InsertBodyColumns<DerivativeRowH5>(t, body_keys);
  if (with.dynamic) {
    HYPAN_F(k_eval), HYPAN_F(CNq_plus_CNalphadot), HYPAN_F(Cmq_plus_Cmalphadot), HYPAN_F(CN_alphadot);
    HYPAN_F(Cm_alphadot), HYPAN_F(CN_q), HYPAN_F(Cm_q);
  }
  if (with.yaw) HYPAN_F(CYr_minus_CYbetadot), HYPAN_F(Cnr_minus_Cnbetadot), HYPAN_F(Clr_minus_Clbetadot);
  if (with.roll) HYPAN_F(CY_p), HYPAN_F(Cn_p), HYPAN_F(Cl_p);
  if (with.unified) {
    HYPAN_F(mach_equivalent), HYPAN_F(superinclination_margin), HYPAN_F(corrected_panels);
    HYPAN_F(clamped_panels);
  }
  if (with.choices) {
    const Id sc(FixedString(kMethodChars), H5Tclose, "string type");
    H5Tinsert(t, "method", HOFFSET(DerivativeRowH5, method), sc);
  }
#undef HYPAN_F
  return t;
}

template <class Row>
void PutBody(Row& r, const std::vector<std::pair<std::string, double>>& body) {
  for (const auto& [k, v] : body) r.body[BodyIndex(k)] = v;
}
// The swept-parameter columns the file has, in SweptParameterKeys order.
std::vector<std::string> PresentBodyKeys(hid_t set);
template <class Row>
std::vector<std::pair<std::string, double>> GetBody(const Row& r, const std::vector<std::string>& keys) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& k : keys) out.emplace_back(k, r.body[BodyIndex(k)]);
  return out;
}

template <std::size_t N>
void Put(char (&dst)[N], const std::string& s) {
  std::memset(dst, 0, N);
  std::memcpy(dst, s.data(), std::min(N, s.size()));
}
// Text read back must be what hypan writes, UTF-8: a damaged file's bytes would otherwise reach
// the terminal, or make the JSON writer throw.
bool IsUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
    i += n;
  }
  return true;
}
std::string CheckedText(std::string s, const std::string& what) {
  if (!IsUtf8(s)) throw std::runtime_error(what + ": text that is not UTF-8 (a damaged file?)");
  return s;
}

template <std::size_t N>
std::string Get(const char (&src)[N]) {
  return CheckedText(std::string(src, strnlen(src, N)), "a text column of a table");
}

CaseRow ToRow(const CaseResult& c) {
  CaseRow r{};
  r.mach = c.mach, r.alpha_deg = c.alpha_deg, r.beta_deg = c.beta_deg, r.k = c.k;
  Put(r.status, c.status);
  Put(r.message, c.message);
  r.CN = c.CN, r.CA = c.CA, r.CY = c.CY, r.CL = c.CL, r.CD = c.CD, r.Cm = c.Cm, r.Cn = c.Cn, r.Cl = c.Cl;
  r.xcp = c.xcp;
  r.CA_pressure = c.CA_pressure, r.CA_friction = c.CA_friction, r.CA_base = c.CA_base;
  r.CN_crossflow = c.CN_crossflow, r.Cm_crossflow = c.Cm_crossflow;
  r.Ch = c.Ch.value_or(0.0);
  PutBody(r, c.body);
  r.reference_area = c.reference_area, r.reference_length = c.reference_length;
  return r;
}
CaseResult FromRow(const CaseRow& r, bool has_hinge, bool has_split, bool has_crossflow,
                   const std::vector<std::string>& body_keys) {
  CaseResult c;
  c.mach = r.mach, c.alpha_deg = r.alpha_deg, c.beta_deg = r.beta_deg, c.k = r.k;
  c.status = Get(r.status);
  c.message = Get(r.message);
  c.CN = r.CN, c.CA = r.CA, c.CY = r.CY, c.CL = r.CL, c.CD = r.CD, c.Cm = r.Cm, c.Cn = r.Cn, c.Cl = r.Cl;
  c.xcp = r.xcp;
  // A file written before the split columns: all of CA was the pressure's.
  if (has_split)
    c.CA_pressure = r.CA_pressure, c.CA_friction = r.CA_friction, c.CA_base = r.CA_base;
  else
    c.CA_pressure = r.CA;
  if (has_crossflow) c.CN_crossflow = r.CN_crossflow, c.Cm_crossflow = r.Cm_crossflow;  // else none (older files)
  if (has_hinge) c.Ch = r.Ch;
  c.body = GetBody(r, body_keys);
  if (!body_keys.empty()) c.reference_area = r.reference_area, c.reference_length = r.reference_length;
  return c;
}
DerivativeRowH5 ToRow(const DerivativeRow& d) {
  DerivativeRowH5 r{};
  r.mach = d.mach, r.k = d.k;
  Put(r.status, d.status);
  Put(r.message, d.message);
  r.CN_alpha = d.CN_alpha, r.Cm_alpha = d.Cm_alpha, r.xcp = d.xcp;
  PutBody(r, d.body);
  if (d.dynamic) {
    const auto& y = *d.dynamic;
    r.k_eval = y.k_eval, r.CNq_plus_CNalphadot = y.CNq_plus_CNalphadot, r.Cmq_plus_Cmalphadot = y.Cmq_plus_Cmalphadot;
    r.CN_alphadot = y.CN_alphadot, r.Cm_alphadot = y.Cm_alphadot, r.CN_q = y.CN_q, r.Cm_q = y.Cm_q;
  }
  if (d.sideslip) r.CY_beta = d.sideslip->CY_beta, r.Cn_beta = d.sideslip->Cn_beta, r.Cl_beta = d.sideslip->Cl_beta;
  if (d.yaw_damping)
    r.CYr_minus_CYbetadot = d.yaw_damping->CY, r.Cnr_minus_Cnbetadot = d.yaw_damping->Cn,
    r.Clr_minus_Clbetadot = d.yaw_damping->Cl;
  if (d.roll_damping) r.CY_p = d.roll_damping->CY, r.Cn_p = d.roll_damping->Cn, r.Cl_p = d.roll_damping->Cl;
  if (d.unified) {
    const auto& u = *d.unified;
    r.mach_equivalent = u.mach_equivalent, r.superinclination_margin = u.superinclination_margin;
    r.corrected_panels = u.corrected_panels, r.clamped_panels = u.clamped_panels;
  }
  std::string method;
  for (const auto& c : d.choices) method += (method.empty() ? "" : "; ") + c.key + "=" + c.value;
  Put(r.method, method);
  return r;
}
DerivativeRow FromRow(const DerivativeRowH5& r, const std::vector<std::string>& body_keys,
                      const DerivativeColumns& with) {
  DerivativeRow d;
  d.mach = r.mach, d.k = r.k;
  d.status = Get(r.status);
  d.message = Get(r.message);
  d.CN_alpha = r.CN_alpha, d.Cm_alpha = r.Cm_alpha, d.xcp = r.xcp;
  d.body = GetBody(r, body_keys);
  if (with.sideslip) d.sideslip = DerivativeRow::Sideslip{r.CY_beta, r.Cn_beta, r.Cl_beta};
  if (with.yaw)
    d.yaw_damping = DerivativeRow::Damping{r.CYr_minus_CYbetadot, r.Cnr_minus_Cnbetadot, r.Clr_minus_Clbetadot};
  if (with.roll) d.roll_damping = DerivativeRow::Damping{r.CY_p, r.Cn_p, r.Cl_p};
  if (with.dynamic)
    d.dynamic = DerivativeRow::Dynamic{r.k_eval,      r.CNq_plus_CNalphadot, r.Cmq_plus_Cmalphadot, r.CN_alphadot,
                                       r.Cm_alphadot, r.CN_q,                r.Cm_q};
  if (with.unified)
    d.unified = DerivativeRow::Unified{r.mach_equivalent, r.superinclination_margin, r.corrected_panels,
                                       r.clamped_panels};
  std::istringstream method(Get(r.method));  // "key=value; key=value" (the reasons are not stored)
  for (std::string item; std::getline(method, item, ';');) {
    const auto first = item.find_first_not_of(' '), eq = item.find('=');
    if (first != std::string::npos && eq != std::string::npos && eq > first)
      d.choices.push_back({item.substr(first, eq - first), item.substr(eq + 1), ""});
  }
  return d;
}

void WriteTable(hid_t where, const char* name, hid_t type, const void* data, std::size_t rows) {
  const hsize_t dims[1] = {rows};
  const Id space(H5Screate_simple(1, dims, nullptr), H5Sclose, "dataspace");
  const Id set(H5Dcreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
               fmt::format("create {}", name));
  if (rows) Check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), fmt::format("write {}", name));
}

// The extent of a dataset that must have `rank` dimensions: a file written by another tool may
// hold any shape, and reading it into a buffer of the expected one would overrun it.
std::vector<hsize_t> Extent(hid_t set, int rank, const std::string& name) {
  const Id space(H5Dget_space(set), H5Sclose, "dataspace of " + name);
  const int n = H5Sget_simple_extent_ndims(space);
  if (n != rank) throw std::runtime_error(fmt::format("HDF5: /{} has {} dimensions, expected {}", name, n, rank));
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank), 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> ReadTable(hid_t where, const char* name, hid_t type) {
  const Id set(H5Dopen2(where, name, H5P_DEFAULT), H5Dclose, fmt::format("open {}", name));
  const std::vector<hsize_t> dims = Extent(set, 1, name);
  std::vector<T> rows(dims[0]);
  if (dims[0]) Check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()), fmt::format("read {}", name));
  return rows;
}

void WriteMatrix(hid_t where, const std::string& name, hid_t type, const void* data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const Id space(H5Screate_simple(2, dims, nullptr), H5Sclose, "dataspace");
  const Id set(H5Dcreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
               "create " + name);
  if (rows > 0 && cols > 0) Check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
}

void StringAttribute(hid_t where, const std::string& name, const std::string& value) {
  const Id type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const Id space(H5Screate(H5S_SCALAR), H5Sclose, "dataspace");
  const Id attr(H5Acreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "attribute " + name);
  const char* p = value.c_str();
  Check(H5Awrite(attr, type, &p), "attribute " + name);
}
void NumberAttribute(hid_t where, const std::string& name, double value) {
  const Id space(H5Screate(H5S_SCALAR), H5Sclose, "dataspace");
  const Id attr(H5Acreate2(where, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "attribute " + name);
  Check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "attribute " + name);
}

bool HasMember(hid_t set, const char* member) {
  const Id type(H5Dget_type(set), H5Tclose, "type");
  return H5Tget_member_index(type, member) >= 0;
}

std::vector<std::string> PresentBodyKeys(hid_t set) {
  std::vector<std::string> keys;
  for (const auto& k : SweptParameterKeys())
    if (HasMember(set, SweptColumn(k).c_str())) keys.push_back(k);
  return keys;
}

std::vector<std::string> BodyKeysOf(const GroupResult& g) {
  std::vector<std::string> keys;
  if (!g.cases.empty())
    for (const auto& [k, _] : g.cases.front().body) keys.push_back(k);
  else if (!g.derivatives.empty())
    for (const auto& [k, _] : g.derivatives.front().body) keys.push_back(k);
  return keys;
}

// Writes through `fill` into a temporary file next to `path`, then renames it into place.
template <class F>
void WriteAtomically(const std::string& path, F fill) {
  const std::string tmp = fmt::format("{}.tmp-{}", path, static_cast<long>(getpid()));
  try {
    {
      // The 1.10 file format checksums its superblock and object headers, so a damaged file is
      // refused on reading instead of crashing the HDF5 library (docs/reliability.md).
      const Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list");
      Check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_LATEST), "format version");
      const Id file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, "create " + tmp);
      fill(file);
      Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + tmp);
    }
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void WriteGroupTables(hid_t where, const GroupResult& g, bool has_hinge) {
  std::vector<CaseRow> cases;
  std::vector<MotionRowH5> motions;
  std::vector<GafRowH5> gaf;
  std::vector<ComponentRowH5> components;
  std::vector<MotionComponentRowH5> motion_components;
  bool component_hinge = false;
  for (const auto& c : g.cases) {
    const auto index = static_cast<std::int64_t>(cases.size());
    cases.push_back(ToRow(c));
    for (const auto& k : c.components) {
      ComponentRowH5 r{
          index, {}, k.CN, k.CA, k.CY, k.Cm, k.Cn, k.Cl, k.Ch.value_or(std::numeric_limits<double>::quiet_NaN())};
      Put(r.component, k.name);
      components.push_back(r);
      component_hinge = component_hinge || k.Ch.has_value();
    }
    for (const auto& m : c.motions)
      for (const auto& [name, ch] : m.component_Ch) {
        MotionComponentRowH5 r{index, {}, {}, ch.real(), ch.imag()};
        Put(r.motion, m.name);
        Put(r.component, name);
        motion_components.push_back(r);
      }
    for (const auto& m : c.motions) {
      MotionRowH5 r{};
      r.case_index = index;
      Put(r.motion, m.name);
      r.CN_re = m.CN.real(), r.CN_im = m.CN.imag(), r.CA_re = m.CA.real(), r.CA_im = m.CA.imag();
      r.CY_re = m.CY.real(), r.CY_im = m.CY.imag(), r.Cm_re = m.Cm.real(), r.Cm_im = m.Cm.imag();
      r.Cn_re = m.Cn.real(), r.Cn_im = m.Cn.imag(), r.Cl_re = m.Cl.real(), r.Cl_im = m.Cl.imag();
      if (m.Ch) r.Ch_re = m.Ch->real(), r.Ch_im = m.Ch->imag();
      motions.push_back(r);
    }
    for (std::size_t i = 0; i < c.gaf.size(); ++i)
      for (std::size_t j = 0; j < c.gaf[i].size(); ++j) {
        GafRowH5 r{};
        r.case_index = index;
        Put(r.mode_i, c.motions.at(i).name);
        Put(r.mode_j, c.motions.at(j).name);
        r.re = c.gaf[i][j].real(), r.im = c.gaf[i][j].imag();
        gaf.push_back(r);
      }
  }
  std::vector<DerivativeRowH5> derivs;
  DerivativeColumns with;
  for (const auto& d : g.derivatives) {
    derivs.push_back(ToRow(d));
    with.dynamic = with.dynamic || d.dynamic.has_value();
    with.unified = with.unified || d.unified.has_value();
    with.choices = with.choices || !d.choices.empty();
    with.yaw = with.yaw || d.yaw_damping.has_value();
    with.roll = with.roll || d.roll_damping.has_value();
    with.sideslip = with.sideslip || d.sideslip.has_value();
  }
  const std::vector<std::string> keys = BodyKeysOf(g);
  const Id ct(CaseType(has_hinge, keys), H5Tclose, "case type"),
      dt(DerivativeType(keys, with), H5Tclose, "derivative type");
  WriteTable(where, "cases", ct, cases.data(), cases.size());
  WriteTable(where, "derivatives", dt, derivs.data(), derivs.size());
  if (!motions.empty()) {
    const Id mt(MotionType(has_hinge), H5Tclose, "motion type"), gt(GafType(), H5Tclose, "gaf type");
    WriteTable(where, "motions", mt, motions.data(), motions.size());
    WriteTable(where, "gaf", gt, gaf.data(), gaf.size());
  }
  if (!components.empty()) {
    const Id kt(ComponentType(component_hinge), H5Tclose, "component type");
    WriteTable(where, "components", kt, components.data(), components.size());
  }
  if (!motion_components.empty()) {
    const Id mt(MotionComponentType(), H5Tclose, "motion component type");
    WriteTable(where, "motion_components", mt, motion_components.data(), motion_components.size());
  }
}

// Reads /components and /motion_components back into the cases (and their motions) they index.
void ReadComponents(hid_t file, std::vector<CaseResult>& cases) {
  auto at = [&](std::int64_t i) -> CaseResult& {
    if (i < 0 || static_cast<std::size_t>(i) >= cases.size())
      throw std::runtime_error("HDF5: component row of no case");
    return cases[static_cast<std::size_t>(i)];
  };
  if (H5Lexists(file, "components", H5P_DEFAULT) > 0) {
    bool hinge = false;
    {
      const Id set(H5Dopen2(file, "components", H5P_DEFAULT), H5Dclose, "open components");
      hinge = HasMember(set, "Ch");
    }
    const Id kt(ComponentType(true), H5Tclose, "component type");
    for (const auto& r : ReadTable<ComponentRowH5>(file, "components", kt)) {
      CaseResult::ComponentLoads k{Get(r.component), r.CN, r.CA, r.CY, r.Cm, r.Cn, r.Cl, std::nullopt};
      if (hinge && !std::isnan(r.Ch)) k.Ch = r.Ch;
      at(r.case_index).components.push_back(k);
    }
  }
  if (H5Lexists(file, "motion_components", H5P_DEFAULT) > 0) {
    const Id mt(MotionComponentType(), H5Tclose, "motion component type");
    for (const auto& r : ReadTable<MotionComponentRowH5>(file, "motion_components", mt)) {
      CaseResult& c = at(r.case_index);
      const std::string motion = Get(r.motion);
      const auto m = std::find_if(c.motions.begin(), c.motions.end(), [&](const auto& x) { return x.name == motion; });
      if (m == c.motions.end()) throw std::runtime_error("HDF5: component hinge moment of unknown motion " + motion);
      m->component_Ch.emplace_back(Get(r.component), std::complex<double>(r.Ch_re, r.Ch_im));
    }
  }
}

// Reads /motions and /gaf back into the cases they index.
void ReadMotions(hid_t file, std::vector<CaseResult>& cases) {
  if (H5Lexists(file, "motions", H5P_DEFAULT) <= 0) return;
  bool hinge = false;
  {
    const Id set(H5Dopen2(file, "motions", H5P_DEFAULT), H5Dclose, "open motions");
    hinge = HasMember(set, "Ch_re");
  }
  const Id mt(MotionType(true), H5Tclose, "motion type"), gt(GafType(), H5Tclose, "gaf type");
  auto at = [&](std::int64_t i) -> CaseResult& {
    if (i < 0 || static_cast<std::size_t>(i) >= cases.size()) throw std::runtime_error("HDF5: motion row of no case");
    return cases[static_cast<std::size_t>(i)];
  };
  for (const auto& r : ReadTable<MotionRowH5>(file, "motions", mt)) {
    CaseResult::MotionLoads m{Get(r.motion),      {r.CN_re, r.CN_im}, {r.CA_re, r.CA_im},
                              {r.CY_re, r.CY_im}, {r.Cm_re, r.Cm_im}, {r.Cn_re, r.Cn_im},
                              {r.Cl_re, r.Cl_im}, std::nullopt,       {}};
    if (hinge) m.Ch = std::complex<double>(r.Ch_re, r.Ch_im);
    at(r.case_index).motions.push_back(m);
  }
  for (auto& c : cases)
    if (!c.motions.empty()) c.gaf.assign(c.motions.size(), std::vector<std::complex<double>>(c.motions.size()));
  for (const auto& r : ReadTable<GafRowH5>(file, "gaf", gt)) {
    CaseResult& c = at(r.case_index);
    auto index = [&](const std::string& name) {
      for (std::size_t i = 0; i < c.motions.size(); ++i)
        if (c.motions[i].name == name) return i;
      throw std::runtime_error("HDF5: generalized force of unknown motion " + name);
    };
    c.gaf[index(Get(r.mode_i))][index(Get(r.mode_j))] = {r.re, r.im};
  }
}

// /cases, /derivatives, /motions and /gaf of a results file or part file.
void ReadResultTables(hid_t file, const std::string& what, std::vector<CaseResult>& cases,
                      std::vector<DerivativeRow>& derivatives, bool& hinge) {
  std::vector<std::string> keys;
  bool split = false, crossflow = false;
  {
    const Id set(H5Dopen2(file, "cases", H5P_DEFAULT), H5Dclose, what + ": no /cases table");
    hinge = HasMember(set, "Ch");
    split = HasMember(set, "CA_friction");
    crossflow = HasMember(set, "CN_crossflow");
    keys = PresentBodyKeys(set);
  }
  DerivativeColumns with;
  {
    const Id set(H5Dopen2(file, "derivatives", H5P_DEFAULT), H5Dclose, what + ": no /derivatives table");
    with.dynamic = HasMember(set, "CN_q");
    with.unified = HasMember(set, "mach_equivalent");
    with.yaw = HasMember(set, "Cnr_minus_Cnbetadot");
    with.roll = HasMember(set, "Cl_p");
    with.sideslip = HasMember(set, "Cn_beta");
  }
  const Id ct(CaseType(true, SweptParameterKeys()), H5Tclose, "case type"),
      dt(DerivativeType(SweptParameterKeys(), {true, true, true, true, true, true}), H5Tclose, "derivative type");
  for (const auto& r : ReadTable<CaseRow>(file, "cases", ct))
    cases.push_back(FromRow(r, hinge, split, crossflow, keys));
  for (const auto& r : ReadTable<DerivativeRowH5>(file, "derivatives", dt))
    derivatives.push_back(FromRow(r, keys, with));
  ReadMotions(file, cases);
  ReadComponents(file, cases);
}

// Complex values as the compound {r, i} (h5py reads it as complex128).
hid_t ComplexType() {
  const hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(std::complex<double>));
  H5Tinsert(t, "r", 0, H5T_NATIVE_DOUBLE);
  H5Tinsert(t, "i", sizeof(double), H5T_NATIVE_DOUBLE);
  return t;
}

// [case, motion, panel] complex Cp of a group's k > 0 cases.
void WriteMotionCp(hid_t where, const std::string& name, const GroupResult& g) {
  const std::size_t motions = g.cases.empty() ? 0 : g.cases.front().motions.size();
  const hsize_t dims[3] = {g.cp_motions.size(), motions, motions ? g.cp_motions.front().size() / motions : 0};
  std::vector<std::complex<double>> flat;
  for (const auto& row : g.cp_motions) flat.insert(flat.end(), row.begin(), row.end());
  const Id type(ComplexType(), H5Tclose, "complex type");
  const Id space(H5Screate_simple(3, dims, nullptr), H5Sclose, "dataspace");
  const Id set(H5Dcreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
               "create " + name);
  if (!flat.empty()) Check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()), "write " + name);
}

void ReadMotionCp(hid_t file, GroupResult& g) {
  if (H5Lexists(file, "cp_motions", H5P_DEFAULT) <= 0) return;
  const Id set(H5Dopen2(file, "cp_motions", H5P_DEFAULT), H5Dclose, "open cp_motions");
  const std::vector<hsize_t> dims = Extent(set, 3, "cp_motions");
  std::vector<std::complex<double>> flat(dims[0] * dims[1] * dims[2]);
  const Id type(ComplexType(), H5Tclose, "complex type");
  if (!flat.empty()) Check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()), "read cp_motions");
  const std::size_t row = dims[1] * dims[2];
  for (hsize_t i = 0; i < dims[0]; ++i)
    g.cp_motions.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(i * row),
                              flat.begin() + static_cast<std::ptrdiff_t>((i + 1) * row));
}

std::vector<double> Flatten(const std::vector<std::vector<double>>& m) {
  std::vector<double> out;
  for (const auto& row : m) out.insert(out.end(), row.begin(), row.end());
  return out;
}

// One /meta attribute as text: a scalar string or number (hypan writes only these). Any other
// shape or type is an error, not a read into a buffer of the wrong size.
std::string ReadMetaAttribute(hid_t attr, const std::string& what) {
  const Id space(H5Aget_space(attr), H5Sclose, what + ": dataspace");
  if (H5Sget_simple_extent_type(space) != H5S_SCALAR)
    throw std::runtime_error(what + ": expected a scalar, found an array or empty attribute");
  const Id type(H5Aget_type(attr), H5Tclose, what + ": type");
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_STRING) {
    const Id mem(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    if (H5Tis_variable_str(type) > 0) {
      H5Tset_size(mem, H5T_VARIABLE);
      H5Tset_cset(mem, H5Tget_cset(type));
      char* value = nullptr;
      Check(H5Aread(attr, mem, &value), what);
      std::string out = value ? value : "";
      H5free_memory(value);
      return CheckedText(std::move(out), what);
    }
    std::vector<char> buf(H5Tget_size(type) + 1, '\0');
    H5Tset_size(mem, buf.size());
    Check(H5Aread(attr, mem, buf.data()), what);
    return CheckedText(std::string(buf.data()), what);
  }
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    throw std::runtime_error(what + ": expected a string or a number");
  double value = 0;
  Check(H5Aread(attr, H5T_NATIVE_DOUBLE, &value), what);
  return fmt::format("{}", value);
}

}  // namespace

std::string JobDigest(const std::string& job_text) {
  // The results' version goes in with the text: a part written when a default changed what the
  // same job computes (2: the viscous crossflow with a flight condition) is recomputed, not merged.
  const std::string text = "hypan results 2\n" + job_text;
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis and prime
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

void WriteGroupPart(const std::string& path, const GroupResult& g, bool has_hinge) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as exceptions, not stack dumps
  WriteAtomically(path, [&](hid_t file) {
    WriteGroupTables(file, g, has_hinge);
    if (!g.job_digest.empty()) StringAttribute(file, "job_digest", g.job_digest);
    if (!g.cp.empty())
      WriteMatrix(file, "cp", H5T_NATIVE_DOUBLE, Flatten(g.cp).data(), g.cp.size(), g.cp.front().size());
    if (!g.cp_motions.empty()) WriteMotionCp(file, "cp_motions", g);
  });
}

GroupResult ReadGroupPart(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path);
  GroupResult g;
  bool hinge = false;
  ReadResultTables(file, path, g.cases, g.derivatives, hinge);
  if (H5Lexists(file, "cp", H5P_DEFAULT) > 0) {
    const Id set(H5Dopen2(file, "cp", H5P_DEFAULT), H5Dclose, "open cp");
    const std::vector<hsize_t> dims = Extent(set, 2, "cp");
    std::vector<double> flat(dims[0] * dims[1]);
    if (!flat.empty()) Check(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()), "read cp");
    for (hsize_t i = 0; i < dims[0]; ++i)
      g.cp.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(i * dims[1]),
                        flat.begin() + static_cast<std::ptrdiff_t>((i + 1) * dims[1]));
  }
  ReadMotionCp(file, g);
  if (H5Aexists(file, "job_digest") > 0) {
    const Id attr(H5Aopen(file, "job_digest", H5P_DEFAULT), H5Aclose, path + ": job_digest");
    g.job_digest = ReadMetaAttribute(attr, path + ": job_digest");
  }
  return g;
}

void WriteResultsFile(const std::string& path, const ResultsFile& r) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  WriteAtomically(path, [&](hid_t file) {
    GroupResult all;
    for (const auto& g : r.groups) {
      all.cases.insert(all.cases.end(), g.cases.begin(), g.cases.end());
      all.derivatives.insert(all.derivatives.end(), g.derivatives.begin(), g.derivatives.end());
    }
    WriteGroupTables(file, all, r.has_hinge);
    // first_case (the group's first row of /cases), mach, k and body of a group's dataset.
    auto group_attributes = [&](hid_t set, std::size_t i, std::size_t first_case) {
      const GroupResult& g = r.groups[i];
      NumberAttribute(set, "first_case", static_cast<double>(first_case));
      if (!g.derivatives.empty()) {
        NumberAttribute(set, "mach", g.derivatives.front().mach);
        NumberAttribute(set, "k", g.derivatives.front().k);
      }
      if (i < r.group_body.size()) NumberAttribute(set, "body", static_cast<double>(r.group_body[i]));
    };
    // /cp/group_NNNN: [case, panel] of the group's cases, rows first_case .. first_case + n - 1.
    const Id cp(H5Gcreate2(file, "cp", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "group cp");
    std::size_t first = 0;
    for (std::size_t i = 0; i < r.groups.size(); ++i) {
      const GroupResult& g = r.groups[i];
      if (!g.cp.empty()) {
        const std::string name = fmt::format("group_{:04d}", i);
        WriteMatrix(cp, name, H5T_NATIVE_DOUBLE, Flatten(g.cp).data(), g.cp.size(), g.cp.front().size());
        const Id set(H5Dopen2(cp, name.c_str(), H5P_DEFAULT), H5Dclose, "open " + name);
        group_attributes(set, i, first);
      }
      first += g.cases.size();
    }
    // /cp_motions/group_NNNN: [case, motion, panel] complex {r, i} of the group's k > 0 cases.
    const bool any_motion_cp =
        std::any_of(r.groups.begin(), r.groups.end(), [](const GroupResult& g) { return !g.cp_motions.empty(); });
    if (any_motion_cp) {
      const Id cm(H5Gcreate2(file, "cp_motions", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "group cp_motions");
      std::size_t first_case = 0;
      for (std::size_t i = 0; i < r.groups.size(); ++i) {
        const GroupResult& g = r.groups[i];
        if (!g.cp_motions.empty()) {
          const std::string name = fmt::format("group_{:04d}", i);
          WriteMotionCp(cm, name, g);
          const Id set(H5Dopen2(cm, name.c_str(), H5P_DEFAULT), H5Dclose, "open " + name);
          group_attributes(set, i, first_case);
          std::string names;
          for (const auto& m : g.cases.front().motions) names += (names.empty() ? "" : ",") + m.name;
          StringAttribute(set, "motions", names);
        }
        first_case += g.cases.size();
      }
    }
    const Id geo(H5Gcreate2(file, "geometry", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "group geometry");
    for (std::size_t b = 0; b < r.meshes.size(); ++b) {
      // One body: /geometry itself; a body sweep: /geometry/body_NNNN with the swept values.
      std::optional<Id> sub;
      hid_t where = geo;
      if (r.meshes.size() > 1) {
        const std::string name = fmt::format("body_{:04d}", b);
        sub.emplace(H5Gcreate2(geo, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "group " + name);
        where = *sub;
      }
      const engine::SurfaceMesh& m = *r.meshes[b].mesh;
      std::vector<double> v, nrm, area;
      std::vector<int> tri;
      for (const auto& p : m.vertices) v.insert(v.end(), {p.x(), p.y(), p.z()});
      for (const auto& t : m.triangles) {
        tri.insert(tri.end(), {t[0], t[1], t[2]});
        const Eigen::Vector3d n = engine::TriangleNormal(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
        nrm.insert(nrm.end(), {n.x(), n.y(), n.z()});
        area.push_back(engine::TriangleArea(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
      }
      WriteMatrix(where, "vertices", H5T_NATIVE_DOUBLE, v.data(), m.vertices.size(), 3);
      WriteMatrix(where, "panels", H5T_NATIVE_INT, tri.data(), m.triangles.size(), 3);
      WriteMatrix(where, "normals", H5T_NATIVE_DOUBLE, nrm.data(), m.triangles.size(), 3);
      WriteMatrix(where, "areas", H5T_NATIVE_DOUBLE, area.data(), m.triangles.size(), 1);
      WriteMatrix(where, "components", H5T_NATIVE_INT, m.component.data(), m.component.size(), 1);
      std::string names;
      for (const auto& c : m.component_names) names += (names.empty() ? "" : ",") + c;
      StringAttribute(where, "component_names", names);
      NumberAttribute(where, "mirror_y", m.mirror_y ? 1.0 : 0.0);
      for (const auto& [k, x] : r.meshes[b].body) NumberAttribute(where, SweptColumn(k), x);
    }
    const Id meta(H5Gcreate2(file, "meta", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "group meta");
    for (const auto& [k, v] : r.meta) StringAttribute(meta, k, v);
    for (const auto& [k, v] : r.meta_numbers) NumberAttribute(meta, k, v);
    NumberAttribute(meta, "reference_area", r.reference_area);
    NumberAttribute(meta, "reference_length", r.reference_length);
  });
}

namespace {
ResultsSummary ReadSummaryOf(const std::string& path) {
  const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path + " (not an HDF5 file?)");
  ResultsSummary s;
  ReadResultTables(file, path, s.cases, s.derivatives, s.has_hinge);
  if (H5Lexists(file, "cp", H5P_DEFAULT) > 0) {
    const Id cp(H5Gopen2(file, "cp", H5P_DEFAULT), H5Gclose, "open cp");
    H5G_info_t info;
    Check(H5Gget_info(cp, &info), "cp info");
    s.cp_groups = info.nlinks;
  }
  if (H5Lexists(file, "meta", H5P_DEFAULT) > 0) {
    const Id meta(H5Gopen2(file, "meta", H5P_DEFAULT), H5Gclose, "open meta");
    H5O_info_t oinfo;
    Check(H5Oget_info2(meta, &oinfo, H5O_INFO_NUM_ATTRS), "meta info");
    for (hsize_t i = 0; i < oinfo.num_attrs; ++i) {
      const Id attr(H5Aopen_by_idx(meta, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                    "attribute");
      char name[256] = {0};
      H5Aget_name(attr, sizeof name, name);
      s.meta[name] = ReadMetaAttribute(attr, fmt::format("/meta attribute '{}'", name));
    }
  }
  return s;
}
}  // namespace

std::optional<std::string> ResultFileJobText(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0) return std::nullopt;
  try {
    const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path);
    if (H5Lexists(file, "meta", H5P_DEFAULT) <= 0) return std::nullopt;
    const Id meta(H5Gopen2(file, "meta", H5P_DEFAULT), H5Gclose, "open meta");
    if (H5Aexists(meta, "hypan_version") <= 0 || H5Aexists(meta, "job_text") <= 0) return std::nullopt;
    const Id attr(H5Aopen(meta, "job_text", H5P_DEFAULT), H5Aclose, "job_text");
    return ReadMetaAttribute(attr, "/meta attribute 'job_text'");
  } catch (const std::runtime_error&) {
    return std::nullopt;  // unreadable or of another shape: not one of ours
  }
}

ResultsSummary ReadResultsSummary(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    return ReadSummaryOf(path);
  } catch (const std::runtime_error& e) {
    // Every message names the file (some come from deep inside the table readers).
    const std::string m = e.what();
    if (m.find(path) != std::string::npos) throw;
    throw std::runtime_error(path + ": " + m);
  }
}

}  // namespace hypan::batch
