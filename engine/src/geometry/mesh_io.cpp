#include "hypan/engine/geometry/mesh_io.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <charconv>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "mesh_io_detail.h"
#include "vtk_mesh_io.h"

namespace hypan::engine {
namespace mesh_detail {  // declared in mesh_io_detail.h

[[noreturn]] void Fail(const std::string& path, const std::string& where, const std::string& what) {
  throw InputError("mesh",
                   where.empty() ? fmt::format("{}: {}", path, what) : fmt::format("{}: {}: {}", path, where, what));
}

std::string Line(std::size_t line) { return fmt::format("line {}", line); }

std::string Quote(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 32; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  return out + (s.size() > 32 ? "...'" : "'");
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  return out;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

// from_chars rejects a leading '+', which every mesh writer may emit; it accepts "nan" and
// "inf", which no mesh may contain: both handled here. The whole token must be the number.
std::optional<double> ParseReal(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> ParseInt(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace mesh_detail

namespace {

using namespace mesh_detail;

// ---------------------------------------------------------------------------------------------
// Reading the file
// ---------------------------------------------------------------------------------------------

std::string ReadFile(const std::string& path) {
  std::error_code ec;
  // ifstream "opens" a directory on Linux and then fails to read: check first.
  if (!std::filesystem::is_regular_file(path, ec)) {
    Fail(path, "", std::filesystem::exists(path, ec) ? "not a regular file" : "file not found");
  }
  constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t{4} << 30;  // ~100 M ASCII triangles
  if (std::filesystem::file_size(path, ec) > kMaxMeshBytes) Fail(path, "", "larger than 4 GiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "", "cannot open file for reading");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) Fail(path, "", "read error");
  return data;
}

// ---------------------------------------------------------------------------------------------
// STL
// ---------------------------------------------------------------------------------------------

std::uint32_t LittleU32(const char* p) {
  const auto b = [p](int i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(p[i])); };
  return b(0) | (b(1) << 8) | (b(2) << 16) | (b(3) << 24);
}

// Byte order fixed by the format, independent of the host.
void PutLittleU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}

// A binary STL may legally start with "solid", so the exact size 84 + 50 n decides first.
bool IsBinaryStl(const std::string& data) {
  if (data.size() >= 84 && 84 + 50 * static_cast<std::uint64_t>(LittleU32(data.data() + 80)) == data.size()) {
    return true;
  }
  const std::string_view head = Trim(std::string_view(data).substr(0, 80));
  return !(head.size() >= 5 && Lower(head.substr(0, 5)) == "solid");
}

SurfaceMesh ReadStlBinary(const std::string& path, const std::string& data) {
  if (data.size() < 84) {
    Fail(path, fmt::format("byte offset {}", data.size()),
         fmt::format("binary STL truncated: {} bytes, the header and facet count need 84", data.size()));
  }
  const std::uint64_t n = LittleU32(data.data() + 80), expected = 84 + 50 * n;
  if (data.size() < expected) {
    const std::uint64_t record = (data.size() - 84) / 50;
    Fail(path, fmt::format("record {} (byte offset {})", record + 1, 84 + 50 * record),
         fmt::format("binary STL truncated: the header declares {} facets ({} bytes), the file has {} bytes", n,
                     expected, data.size()));
  }
  if (data.size() > expected) {
    Fail(path, fmt::format("byte offset {}", expected),
         fmt::format("binary STL has {} bytes after the {} facets its header declares", data.size() - expected, n));
  }
  if (3 * n > static_cast<std::uint64_t>(INT_MAX)) Fail(path, "", fmt::format("too many facets ({})", n));
  SurfaceMesh mesh;
  const int comp = mesh.ComponentId("stl");
  for (std::uint64_t r = 0; r < n; ++r) {
    const std::uint64_t record = 84 + 50 * r;  // normal (12 bytes), 3 vertices, attribute (2)
    for (int v = 0; v < 3; ++v) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t at = record + 12 + 12 * v + 4 * k;
        p[k] = std::bit_cast<float>(LittleU32(data.data() + at));
        if (!std::isfinite(p[k])) {
          Fail(path, fmt::format("record {} (byte offset {})", r + 1, at), "vertex coordinate is NaN or infinite");
        }
      }
      mesh.AddVertex(p);
    }
    const int first = static_cast<int>(3 * r);
    mesh.AddTriangle(first, first + 1, first + 2, comp);
  }
  return mesh;
}

// Recursive-descent reader of "solid ... facet normal ... outer loop vertex x3 endloop endfacet
// ... endsolid", repeated per solid. Keywords are case-insensitive (some exporters shout).
class StlAsciiReader {
 public:
  StlAsciiReader(const std::string& path, std::string_view text) : path_(path), tok_(text) {}

  SurfaceMesh Read() {
    std::string_view t;
    while (tok_.Next(t)) {
      if (Lower(t) != "solid")
        Fail(path_, Line(tok_.token_line()), fmt::format("expected 'solid', found {}", Quote(t)));
      const std::string name(tok_.RestOfLine());
      const int comp = mesh_.ComponentId(name.empty() ? "stl" : name);
      while (true) {
        const std::string word = Lower(Expect("'facet' or 'endsolid'"));
        if (word == "endsolid") break;
        if (word != "facet") Unexpected("'facet' or 'endsolid'", word);
        Facet(comp);
      }
      tok_.RestOfLine();  // the optional name after endsolid
    }
    return std::move(mesh_);
  }

 private:
  std::string_view Expect(const char* what) {
    std::string_view t;
    if (!tok_.Next(t)) Fail(path_, Line(tok_.line()), fmt::format("file ends where {} was expected", what));
    return t;
  }

  [[noreturn]] void Unexpected(const std::string& what, std::string_view found) {
    Fail(path_, Line(tok_.token_line()), fmt::format("expected {}, found {}", what, Quote(found)));
  }

  void Keyword(const char* kw) {
    const std::string_view t = Expect(kw);
    if (Lower(t) != kw) Unexpected(fmt::format("'{}'", kw), t);
  }

  double Number() {
    const std::string_view t = Expect("a number");
    const auto v = ParseReal(t);
    if (!v) Fail(path_, Line(tok_.token_line()), fmt::format("{} is not a finite number", Quote(t)));
    return *v;
  }

  // The facet normal is only checked to be a number (exporters write "nan" for degenerate
  // facets): orientation comes from the vertex order.
  void NormalComponent() {
    const std::string_view t = Expect("a number");
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (!ParseReal(t) && (ec != std::errc() || end != t.data() + t.size())) {
      Fail(path_, Line(tok_.token_line()), fmt::format("facet normal {} is not a number", Quote(t)));
    }
  }

  void Facet(int comp) {
    Keyword("normal");
    for (int k = 0; k < 3; ++k) NormalComponent();
    Keyword("outer");
    Keyword("loop");
    const int first = static_cast<int>(mesh_.vertices.size());
    if (first > INT_MAX - 3) Fail(path_, Line(tok_.line()), "too many vertices");
    for (int v = 0; v < 3; ++v) {
      Keyword("vertex");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = Number();
      mesh_.AddVertex(p);
    }
    Keyword("endloop");
    Keyword("endfacet");
    mesh_.AddTriangle(first, first + 1, first + 2, comp);
  }

  const std::string& path_;
  Tokens tok_;
  SurfaceMesh mesh_;
};

// ---------------------------------------------------------------------------------------------
// Cart3D .tri: "nVerts nTris", nVerts x (x y z), nTris x (i j k, 1-based), nTris x comp (optional)
// ---------------------------------------------------------------------------------------------

class TriReader {
 public:
  TriReader(const std::string& path, std::string_view text) : path_(path), size_(text.size()), tok_(text) {}

  SurfaceMesh Read() {
    Header();
    for (long long i = 1; i <= nv_; ++i) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view t = Expect("vertex", i, nv_);
        const auto v = ParseReal(t);
        if (!v) Bad(fmt::format("vertex {}: {} is not a finite number", i, Quote(t)));
        p[k] = *v;
      }
      mesh_.AddVertex(p);
    }
    std::vector<std::array<int, 3>> tris(static_cast<std::size_t>(nt_));
    for (long long i = 1; i <= nt_; ++i) {
      for (int k = 0; k < 3; ++k) tris[i - 1][k] = Index(Expect("triangle", i, nt_), i);
    }
    Components(tris);
    return std::move(mesh_);
  }

 private:
  void Header() {
    std::string_view a, b;
    if (!tok_.Next(a) || !tok_.Next(b) || tok_.token_line() != 1) {
      Fail(path_, Line(1), "expected the header 'nVerts nTris' on the first line");
    }
    const auto nv = ParseInt(a), nt = ParseInt(b);
    if (!nv || !nt || *nv < 0 || *nt < 0) {
      Fail(path_, Line(1), fmt::format("header {} {} is not two counts 'nVerts nTris'", Quote(a), Quote(b)));
    }
    nv_ = *nv;
    nt_ = *nt;
    if (!Trim(tok_.RestOfLine()).empty()) Fail(path_, Line(1), "header must hold exactly 'nVerts nTris'");
    // Each number takes at least two bytes: bounds the allocation a corrupt header could demand.
    if (nv_ > INT_MAX || nt_ > INT_MAX || 3 * (nv_ + nt_) > static_cast<long long>(size_ / 2 + 1)) {
      Fail(path_, Line(1),
           fmt::format("header declares {} vertices and {} triangles, more than the file's {} bytes "
                       "can hold",
                       nv_, nt_, size_));
    }
  }

  std::string Counts() const { return fmt::format("(header: {} vertices, {} triangles)", nv_, nt_); }

  [[noreturn]] void Bad(const std::string& what) {
    Fail(path_, Line(tok_.token_line()), fmt::format("{} {}", what, Counts()));
  }

  std::string_view Expect(const char* section, long long i, long long n) {
    std::string_view t;
    if (!tok_.Next(t)) {
      Fail(path_, Line(tok_.line()), fmt::format("file ends while reading {} {} of {} {}", section, i, n, Counts()));
    }
    return t;
  }

  int Index(std::string_view t, long long tri) {
    const auto v = ParseInt(t);
    if (!v) Bad(fmt::format("triangle {}: {} is not a vertex index", tri, Quote(t)));
    if (*v < 1 || *v > nv_) Bad(fmt::format("triangle {}: vertex index {} out of range 1..{}", tri, *v, nv_));
    return static_cast<int>(*v - 1);
  }

  // The component section is optional (a common variant stops after the triangles): either
  // one id per triangle or nothing; anything else means the counts are wrong.
  void Components(const std::vector<std::array<int, 3>>& tris) {
    std::string_view t;
    const bool present = tok_.Next(t);
    for (long long i = 1; i <= nt_; ++i) {
      long long id = 1;  // Cart3D's default component
      if (present) {
        if (i > 1) t = Expect("component id", i, nt_);
        const auto v = ParseInt(t);
        if (!v || *v < INT_MIN || *v > INT_MAX) {
          Bad(fmt::format("component of triangle {}: {} is not an integer id", i, Quote(t)));
        }
        id = *v;
      }
      const auto& tri = tris[i - 1];
      mesh_.AddTriangle(tri[0], tri[1], tri[2], mesh_.ComponentId(fmt::format("comp{}", id)));
    }
    if (tok_.Next(t)) Bad(fmt::format("unexpected {} after the last section", Quote(t)));
  }

  const std::string& path_;
  std::size_t size_;
  Tokens tok_;
  SurfaceMesh mesh_;
  long long nv_ = 0, nt_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Nastran bulk data: GRID, CTRIA3, CQUAD4 in free field (commas) or small field (8 columns)
// ---------------------------------------------------------------------------------------------

// Cards that carry nothing for a surface mesh but are common in real decks. Anything else is an
// error, since silently skipping an unknown card could drop geometry (INCLUDE, CTRIA6, GRID*...).
constexpr std::array<std::string_view, 27> kIgnoredCards = {
    "NASTRAN", "SOL",    "CEND",   "ID",     "TIME",   "PARAM",  "PSHELL", "PCOMP", "MAT1",
    "MAT2",    "MAT8",   "CORD1R", "CORD2R", "CORD2C", "CORD2S", "SPC",    "SPC1",  "SPCADD",
    "FORCE",   "MOMENT", "LOAD",   "PLOAD2", "PLOAD4", "GRAV",   "EIGRL",  "CONM2", "ECHOOFF"};

struct NastranElement {
  long long eid = 0, pid = 0;
  std::vector<long long> grids;  // 3 (CTRIA3) or 4 (CQUAD4)
  std::size_t line = 0;
};

// Splits a card into fields: free field on commas, otherwise 8-column small field with tabs
// expanded to 8-column stops. Text after '$' is a comment.
std::vector<std::string_view> SplitFields(std::string_view line, std::string& storage) {
  line = line.substr(0, line.find('$'));
  std::vector<std::string_view> fields;
  if (line.find(',') != std::string_view::npos) {
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(Trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
      if (comma == std::string_view::npos) return fields;
      start = comma + 1;
    }
  }
  storage.clear();
  for (char c : line) {
    if (c == '\t')
      storage.append(8 - storage.size() % 8, ' ');
    else
      storage += c;
    if (storage.size() >= 80) break;
  }
  for (std::size_t col = 0; col < storage.size() && fields.size() < 10; col += 8) {
    fields.push_back(Trim(std::string_view(storage).substr(col, 8)));
  }
  return fields;
}

// Nastran reals may drop the 'E': "1.-3" is 1.e-3, "-2.5+2" is -2.5e2; 'D' exponents too.
std::optional<double> NastranReal(std::string_view s) {
  std::string t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool sign = c == '+' || c == '-';
    if (sign && i > 0 && s[i - 1] != 'e' && s[i - 1] != 'E' && s[i - 1] != 'd' && s[i - 1] != 'D') t += 'e';
    t += (c == 'd' || c == 'D') ? 'e' : c;
  }
  return ParseReal(t);
}

class NastranReader {
 public:
  // grids_only: the GRID cards alone (a structural model's points), every other card skipped.
  NastranReader(const std::string& path, std::string_view text, bool grids_only = false)
      : path_(path), text_(text), grids_only_(grids_only) {}

  SurfaceMesh Read() {
    Parse();
    return Build();
  }

  std::vector<NastranGrid> ReadGrids() {
    Parse();
    std::vector<NastranGrid> out;
    for (const auto& [id, index] : grid_index_)
      out.push_back({id, coords_[static_cast<std::size_t>(index)], grid_lines_[static_cast<std::size_t>(index)]});
    std::sort(out.begin(), out.end(), [](const NastranGrid& a, const NastranGrid& b) { return a.line < b.line; });
    return out;
  }

 private:
  void Parse() {
    std::vector<std::string_view> lines;
    for (std::size_t start = 0; start <= text_.size();) {
      const std::size_t nl = text_.find('\n', start);
      lines.push_back(text_.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
      if (nl == std::string_view::npos) break;
      start = nl + 1;
    }
    // Executive and case control (before BEGIN BULK) are free-form and say nothing about geometry.
    std::size_t first = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (Upper(Trim(lines[i])).starts_with("BEGIN BULK")) {
        first = i + 1;
        break;
      }
    }
    for (std::size_t i = first; i < lines.size(); ++i) {
      const std::string_view trimmed = Trim(lines[i]);
      if (trimmed.empty() || trimmed.front() == '$') continue;
      if (Upper(trimmed).starts_with("ENDDATA")) break;
      Card(lines[i], i + 1);
    }
  }

  [[noreturn]] void Bad(std::size_t line, const std::string& what) { Fail(path_, Line(line), what); }

  void Card(std::string_view text, std::size_t line) {
    std::string storage;
    const std::vector<std::string_view> f = SplitFields(text, storage);
    const std::string_view first = f.empty() ? std::string_view() : f[0];
    // Continuations ('+', '*' or a blank name field) carry only fields this reader ignores.
    if (first.empty() || first.front() == '+' || first.front() == '*') {
      if (!have_card_) Bad(line, "continuation line without a preceding card");
      return;
    }
    have_card_ = true;
    const std::string name = Upper(first.substr(0, first.find(' ')));
    if (grids_only_) {
      if (name == "GRID*") Bad(line, "large-field GRID* cards are not supported (use small or free field)");
      if (name == "GRID") {
        if (Upper(first) != name) Bad(line, fmt::format("malformed GRID card: the name field is {}", Quote(first)));
        Grid(f, line);
      }
      return;
    }
    if (name.ends_with('*'))
      Bad(line, fmt::format("large-field card {} is not supported (use small or free field)", Quote(name)));
    if (name == "GRID" || name == "CTRIA3" || name == "CQUAD4") {
      if (Upper(first) != name) Bad(line, fmt::format("malformed {} card: the name field is {}", name, Quote(first)));
      if (name == "GRID")
        Grid(f, line);
      else
        Element(f, line, name == "CTRIA3" ? 3 : 4);
      return;
    }
    if (std::find(kIgnoredCards.begin(), kIgnoredCards.end(), name) == kIgnoredCards.end()) {
      Bad(line, fmt::format("unknown card {} (supported: GRID, CTRIA3, CQUAD4)", Quote(name)));
    }
  }

  static std::string_view Field(const std::vector<std::string_view>& f, std::size_t k) {
    return k < f.size() ? f[k] : std::string_view();
  }

  long long PositiveId(const std::vector<std::string_view>& f, std::size_t k, const char* what, std::size_t line) {
    const auto v = ParseInt(Field(f, k));
    if (!v || *v <= 0) Bad(line, fmt::format("{} {} is not a positive integer", what, Quote(Field(f, k))));
    return *v;
  }

  // GRID ID CP X1 X2 X3 [CD PS SEID]: blank coordinates are 0 (the Nastran default).
  void Grid(const std::vector<std::string_view>& f, std::size_t line) {
    const long long id = PositiveId(f, 1, "GRID id", line);
    const std::string_view cp = Field(f, 2);
    if (!cp.empty() && ParseInt(cp) != 0) {
      Bad(line, fmt::format("GRID {}: coordinate system CP={} is not supported (only the basic system, CP blank or 0)",
                            id, Quote(cp)));
    }
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view t = Field(f, 3 + k);
      const auto v = t.empty() ? std::optional<double>(0.0) : NastranReal(t);
      if (!v) Bad(line, fmt::format("GRID {}: X{} = {} is not a finite number", id, k + 1, Quote(t)));
      p[k] = *v;
    }
    // A structural model's displacements are in each grid's CD system: only the basic one is read.
    const std::string_view cd = Field(f, 6);
    if (grids_only_ && !cd.empty() && ParseInt(cd) != 0)
      Bad(line, fmt::format("GRID {}: displacement coordinate system CD={} is not supported (only the basic system, "
                            "CD blank or 0)",
                            id, Quote(cd)));
    if (!grid_index_.emplace(id, static_cast<int>(coords_.size())).second)
      Bad(line, fmt::format("duplicate GRID {}", id));
    coords_.push_back(p);
    grid_lines_.push_back(line);
  }

  // CTRIA3 / CQUAD4 EID PID G1 .. Gn; a blank PID defaults to the EID (Nastran rule). Grids may
  // be defined after the elements that use them, so references are resolved in Build().
  void Element(const std::vector<std::string_view>& f, std::size_t line, int corners) {
    NastranElement e;
    e.eid = PositiveId(f, 1, "element id", line);
    e.pid = Field(f, 2).empty() ? e.eid : PositiveId(f, 2, "property id", line);
    for (int k = 0; k < corners; ++k) e.grids.push_back(PositiveId(f, 3 + k, "grid id", line));
    e.line = line;
    if (!element_ids_.insert(e.eid).second) Bad(line, fmt::format("duplicate element id {}", e.eid));
    elements_.push_back(std::move(e));
  }

  SurfaceMesh Build() {
    SurfaceMesh mesh;
    mesh.vertices = coords_;
    for (const NastranElement& e : elements_) {
      std::array<int, 4> v{};
      for (std::size_t k = 0; k < e.grids.size(); ++k) {
        const auto it = grid_index_.find(e.grids[k]);
        if (it == grid_index_.end())
          Bad(e.line, fmt::format("element {} references undefined GRID {}", e.eid, e.grids[k]));
        v[k] = it->second;
      }
      const int comp = mesh.ComponentId(fmt::format("pid{}", e.pid));
      mesh.AddTriangle(v[0], v[1], v[2], comp);
      if (e.grids.size() == 4) mesh.AddTriangle(v[0], v[2], v[3], comp);  // the 1-3 diagonal
    }
    return mesh;
  }

  const std::string& path_;
  std::string_view text_;
  bool grids_only_ = false;
  bool have_card_ = false;
  std::unordered_map<long long, int> grid_index_;
  std::unordered_set<long long> element_ids_;
  std::vector<Eigen::Vector3d> coords_;
  std::vector<std::size_t> grid_lines_;
  std::vector<NastranElement> elements_;
};

// ---------------------------------------------------------------------------------------------
// Post-processing and writing
// ---------------------------------------------------------------------------------------------

// Checks that the readers kept their promises, then welds relative to the mesh size.
void Finish(const std::string& path, SurfaceMesh& mesh, double relative) {
  if (mesh.triangles.empty() || mesh.vertices.empty()) Fail(path, "", "the file holds no triangles");
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) Fail(path, "", "non-finite vertex coordinate");
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      if (i < 0 || i >= nv) Fail(path, "", "triangle vertex index out of range");
    }
  }
  const double diagonal = (hi - lo).norm();
  if (!std::isfinite(diagonal)) Fail(path, "", "coordinates too large: the bounding box diagonal overflows");
  const std::size_t before = mesh.triangles.size();
  WeldVertices(mesh, relative * diagonal);
  if (mesh.triangles.empty()) {
    Fail(path, "",
         fmt::format("all {} triangles are degenerate (after welding vertices within {:g})", before,
                     relative * diagonal));
  }
}

// Binary STL stores float32: a larger coordinate would be written as infinity.
void CheckWritable(const SurfaceMesh& mesh, bool binary) {
  const int nv = static_cast<int>(mesh.vertices.size());
  const double limit = binary ? std::numeric_limits<float>::max() : std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!(mesh.vertices[i].cwiseAbs().maxCoeff() <= limit)) {
      throw InputError("mesh", fmt::format("vertex {} is not finite{}", i, binary ? " in float32" : ""));
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int i : mesh.triangles[t]) {
      if (i < 0 || i >= nv) throw InputError("mesh", fmt::format("triangle {} has vertex index {} out of range", t, i));
    }
  }
}

// One solid per component (in component order; triangles without a valid component go last, as
// "stl"). fmt's "{}" prints the shortest decimal that reads back to the same double.
std::string StlAscii(const SurfaceMesh& mesh) {
  const int nc = static_cast<int>(mesh.component_names.size());
  const auto comp_of = [&](std::size_t t) {
    const int c = t < mesh.component.size() ? mesh.component[t] : -1;
    return c >= 0 && c < nc ? c : nc;
  };
  std::string out;
  for (int c = 0; c <= nc; ++c) {
    std::string name = c < nc ? mesh.component_names[c] : "stl";
    std::replace_if(
        name.begin(), name.end(), [](char ch) { return ch == '\n' || ch == '\r'; }, '_');
    if (Trim(name).empty()) name = "stl";
    bool any = false;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (comp_of(t) != c) continue;
      if (!any) out += fmt::format("solid {}\n", name);
      any = true;
      const auto& tri = mesh.triangles[t];
      const auto &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &d = mesh.vertices[tri[2]];
      const Eigen::Vector3d n = (b - a).cross(d - a).normalized();  // zero for a degenerate facet
      out += fmt::format("  facet normal {} {} {}\n    outer loop\n", n.x(), n.y(), n.z());
      for (const auto* v : {&a, &b, &d}) out += fmt::format("      vertex {} {} {}\n", v->x(), v->y(), v->z());
      out += "    endloop\n  endfacet\n";
    }
    if (any) out += fmt::format("endsolid {}\n", name);
  }
  return out;
}

std::string StlBinary(const SurfaceMesh& mesh) {
  if (mesh.triangles.size() > UINT32_MAX) throw InputError("mesh", "too many triangles for binary STL");
  // The header must not start with "solid", or older readers take the file for ASCII.
  std::string out = "hypan binary STL";
  out.resize(80, ' ');
  PutLittleU32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  out.reserve(84 + 50 * mesh.triangles.size());
  const auto put = [&out](const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) PutLittleU32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v[k])));
  };
  for (const auto& tri : mesh.triangles) {
    const auto &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    put((b - a).cross(c - a).normalized());
    put(a);
    put(b);
    put(c);
    out.append(2, '\0');  // attribute byte count
  }
  return out;
}

// Temporary file in the target's directory, then rename: readers never see a partial file.
void WriteAtomically(const std::string& path, const std::string& bytes) {
  static std::atomic<unsigned> counter{0};
  const std::string tmp =
      fmt::format("{}.tmp{}-{}", path, std::chrono::steady_clock::now().time_since_epoch().count(), counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(fmt::format("{}: cannot write file", path));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(fmt::format("{}: cannot replace file: {}", path, ec.message()));
  }
}

}  // namespace

MeshFormat FormatFromName(const std::string& name) {
  const std::string n = Lower(name);
  if (n == "auto") return MeshFormat::kAuto;
  if (n == "stl") return MeshFormat::kStl;
  if (n == "tri" || n == "cart3d") return MeshFormat::kCart3dTri;
  if (n == "nastran" || n == "bdf" || n == "nas") return MeshFormat::kNastran;
  if (n == "vtk") return MeshFormat::kVtkLegacy;
  if (n == "vtp") return MeshFormat::kVtp;
  throw InputError("format", fmt::format("unknown mesh format '{}' (stl, tri, nastran, vtk, vtp)", name));
}

MeshFormat FormatFromPath(const std::string& path) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext == ".stl") return MeshFormat::kStl;
  if (ext == ".tri") return MeshFormat::kCart3dTri;
  if (ext == ".bdf" || ext == ".nas" || ext == ".dat") return MeshFormat::kNastran;
  if (ext == ".vtk") return MeshFormat::kVtkLegacy;
  if (ext == ".vtp") return MeshFormat::kVtp;
  Fail(path, "",
       fmt::format("cannot tell the mesh format from the extension '{}' (.stl, .tri, .bdf, .nas, .dat, "
                   ".vtk, .vtp); name the format",
                   ext));
}

SurfaceMesh ReadMesh(const std::string& path, MeshFormat format, double weld_tolerance_relative) {
  if (!(weld_tolerance_relative >= 0) || !std::isfinite(weld_tolerance_relative)) {
    throw InputError("weld_tolerance_relative",
                     fmt::format("weld tolerance must be finite and >= 0 (got {})", weld_tolerance_relative));
  }
  if (format == MeshFormat::kAuto) format = FormatFromPath(path);
  const std::string data = ReadFile(path);
  if (data.empty()) Fail(path, "", "file is empty");
  SurfaceMesh mesh;
  switch (format) {
    case MeshFormat::kStl:
      mesh = IsBinaryStl(data) ? ReadStlBinary(path, data) : StlAsciiReader(path, data).Read();
      break;
    case MeshFormat::kCart3dTri:
      mesh = TriReader(path, data).Read();
      break;
    case MeshFormat::kNastran:
      mesh = NastranReader(path, data).Read();
      break;
    case MeshFormat::kVtkLegacy:
      mesh = ReadVtkLegacy(path, data);
      break;
    case MeshFormat::kVtp:
      mesh = ReadVtp(path, data);
      break;
    case MeshFormat::kAuto:
      break;  // resolved above
  }
  Finish(path, mesh, weld_tolerance_relative);
  return mesh;
}

std::vector<NastranGrid> ReadNastranGrids(const std::string& path) {
  const std::string data = ReadFile(path);
  if (data.empty()) Fail(path, "", "file is empty");
  std::vector<NastranGrid> grids = NastranReader(path, data, true).ReadGrids();
  if (grids.empty()) Fail(path, "", "the file holds no GRID cards");
  return grids;
}

void WriteStl(const SurfaceMesh& mesh, const std::string& path, bool binary) {
  CheckWritable(mesh, binary);
  WriteAtomically(path, binary ? StlBinary(mesh) : StlAscii(mesh));
}

}  // namespace hypan::engine
