// Surface-mesh import/export: STL round trips of a parametric body, .tri, Nastran and VTK (.vtk,
// .vtp) readers on hand-written files, a .vtp round trip through hypan's writer, error messages naming file and
// line/record, and randomized corruption (the readers return a valid mesh or throw InputError, nothing else).
#include "hypan/engine/geometry/mesh_io.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hypan/batch/mesh_output.h"
#include "hypan/engine/core/errors.h"
#include "hypan/engine/geometry/bodies.h"
#include "support/test_bodies.h"

namespace hypan::engine {
namespace {

namespace fs = std::filesystem;

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / fmt_dir(info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  static std::string fmt_dir(const std::string& test) {
    return "hypan_mesh_io_" + test + "_" + std::to_string(std::random_device{}());
  }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::string Write(const std::string& name, const std::string& content) const {
    const std::string path = Path(name);
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  static std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path dir_;
};

// The message of the InputError that reading `path` throws (field "mesh"); "" and a test failure
// when it throws nothing or something else.
std::string ReadError(const std::string& path, MeshFormat format = MeshFormat::kAuto) {
  try {
    ReadMesh(path, format);
    ADD_FAILURE() << "no error reading " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "mesh");
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
  return "";
}

#define EXPECT_ERROR_NAMES(path, where)                                   \
  do {                                                                    \
    const std::string msg_ = ReadError(path);                             \
    EXPECT_NE(msg_.find(path), std::string::npos) << msg_;                \
    EXPECT_NE(msg_.find(where), std::string::npos) << msg_;               \
  } while (0)

SurfaceMesh OgiveCylinder() {
  BodySpec s = hypan::testing_support::OgiveCylinder(3, 1, 5);
  return MakeBody(s);
}

// Triangles in the order an ASCII STL writes them (grouped by component, stable).
std::vector<std::size_t> ComponentOrder(const SurfaceMesh& m) {
  std::vector<std::size_t> order;
  for (std::size_t c = 0; c < m.component_names.size(); ++c) {
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.component[t] == static_cast<int>(c)) order.push_back(t);
    }
  }
  return order;
}

void ExpectSamePanels(const SurfaceMesh& orig, const SurfaceMesh& read, const std::vector<std::size_t>& order,
                      const std::function<double(double)>& stored, bool same_components) {
  ASSERT_EQ(read.triangles.size(), orig.triangles.size());
  ASSERT_EQ(order.size(), orig.triangles.size());
  for (std::size_t t = 0; t < order.size(); ++t) {
    const auto &o = orig.triangles[order[t]], &r = read.triangles[t];
    for (int k = 0; k < 3; ++k) {
      for (int d = 0; d < 3; ++d) {
        ASSERT_EQ(read.vertices[r[k]][d], stored(orig.vertices[o[k]][d])) << "triangle " << t << " corner " << k;
      }
    }
    if (same_components) {
      ASSERT_EQ(read.component_names[read.component[t]], orig.component_names[orig.component[order[t]]]);
    }
  }
  const MeshProperties p = ComputeMeshProperties(read);
  EXPECT_EQ(p.open_edges, 0u);
  EXPECT_EQ(p.nonmanifold_edges, 0u);
  EXPECT_NEAR(p.volume, ComputeMeshProperties(orig).volume, 1e-5 * ComputeMeshProperties(orig).volume);
}

TEST_F(MeshIo, AsciiStlRoundTripOfOgiveCylinder) {
  const SurfaceMesh body = OgiveCylinder();
  ASSERT_GT(body.component_names.size(), 1u);
  const std::string path = Path("ogive.stl");
  WriteStl(body, path, /*binary=*/false);
  EXPECT_EQ(Slurp(path).rfind("solid", 0), 0u);
  const SurfaceMesh read = ReadMesh(path);
  // Shortest round-trip decimals: the doubles come back exactly.
  ExpectSamePanels(body, read, ComponentOrder(body), [](double x) { return x; }, true);
  EXPECT_EQ(read.vertices.size(), body.vertices.size());  // welding restored the sharing
}

TEST_F(MeshIo, BinaryStlRoundTripOfOgiveCylinder) {
  const SurfaceMesh body = OgiveCylinder();
  const std::string path = Path("ogive.stl");
  WriteStl(body, path, /*binary=*/true);
  EXPECT_EQ(Slurp(path).size(), 84 + 50 * body.triangles.size());
  std::vector<std::size_t> order(body.triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const SurfaceMesh read = ReadMesh(path);
  ExpectSamePanels(body, read, order, [](double x) { return static_cast<double>(static_cast<float>(x)); }, false);
  EXPECT_EQ(read.component_names, std::vector<std::string>{"stl"});
}

TEST_F(MeshIo, BinaryStlWhoseHeaderStartsWithSolid) {
  const SurfaceMesh body = OgiveCylinder();
  const std::string path = Path("solid.stl");
  WriteStl(body, path, true);
  std::string bytes = Slurp(path);
  bytes.replace(0, 11, "solid named");
  Write("solid.stl", bytes);
  EXPECT_EQ(ReadMesh(path).triangles.size(), body.triangles.size());
  EXPECT_EQ(ReadMesh(path, MeshFormat::kStl).triangles.size(), body.triangles.size());
}

TEST_F(MeshIo, WriteStlReplacesAtomicallyAndLeavesNoTemporaries) {
  const SurfaceMesh body = OgiveCylinder();
  const std::string path = Path("out.stl");
  WriteStl(body, path, false);
  WriteStl(body, path, true);  // replaces the ASCII file
  EXPECT_EQ(Slurp(path).size(), 84 + 50 * body.triangles.size());
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  EXPECT_THROW(WriteStl(body, Path("no/such/dir/out.stl"), true), std::runtime_error);
}

TEST_F(MeshIo, AsciiStlMultipleSolidsBecomeComponents) {
  const std::string facet =
      "facet normal 0 0 1\n outer loop\n  vertex {} 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n endloop\nendfacet\n";
  auto f = [&](const char* x) { std::string s = facet; return s.replace(s.find("{}"), 2, x); };
  const std::string path = Write("two.stl", "solid wing left\n" + f("0") + "endsolid wing left\nSOLID\n" +
                                                f("+1.5e0") + "ENDSOLID\n");
  const SurfaceMesh m = ReadMesh(path);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.component_names, (std::vector<std::string>{"wing left", "stl"}));
  EXPECT_EQ(m.component, (std::vector<int>{0, 1}));
  EXPECT_EQ(m.vertices[m.triangles[1][0]], Eigen::Vector3d(1.5, 0, 0));
}

// A closed tetrahedron, outward oriented, with two components.
const char* kTetraTri =
    "4 4\n"
    "0 0 0\n"
    "1.0 0.0 0.0\n"
    "0 2.5E-1 0\n"
    "0 0 +1e0\n"
    "1 3 2\n"
    "1 2 4\n"
    "1 4 3\n"
    "2 3 4\n"
    "1\n1\n2\n2\n";

TEST_F(MeshIo, Cart3dTriWithComponents) {
  const SurfaceMesh m = ReadMesh(Write("tetra.tri", kTetraTri));
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.vertices[m.triangles[0][1]], Eigen::Vector3d(0, 0.25, 0));
  EXPECT_EQ(m.vertices[m.triangles[1][2]], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(m.component_names, (std::vector<std::string>{"comp1", "comp2"}));
  EXPECT_EQ(m.component, (std::vector<int>{0, 0, 1, 1}));
  const MeshProperties p = ComputeMeshProperties(m);
  EXPECT_EQ(p.open_edges, 0u);
  EXPECT_NEAR(p.volume, 0.25 / 6, 1e-15);
}

TEST_F(MeshIo, Cart3dTriWithoutComponentSection) {
  std::string text = kTetraTri;
  text.resize(text.find("1\n1\n2\n2\n"));
  const SurfaceMesh m = ReadMesh(Write("tetra.tri", text), MeshFormat::kCart3dTri);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.component_names, std::vector<std::string>{"comp1"});
  EXPECT_EQ(ComputeMeshProperties(m).open_edges, 0u);
}

// Small-field card: each field left-justified in 8 columns.
std::string Small(std::initializer_list<const char*> fields) {
  std::string line;
  for (const char* f : fields) {
    std::string s = f;
    s.resize(8, ' ');
    line += s;
  }
  return line + "\n";
}

std::string Free(std::initializer_list<const char*> fields) {
  std::string line;
  for (const char* f : fields) {
    if (!line.empty()) line += ',';
    line += f;
  }
  return line + "\n";
}

// Unit cube: 8 grids (some in short-form reals), 5 outward CQUAD4 faces (PID 1) and the top as
// two CTRIA3 (PID 2), with executive/case control and harmless cards around it.
std::string CubeDeck(const std::function<std::string(std::initializer_list<const char*>)>& card) {
  std::string d = "SOL 101\nCEND\nTITLE = cube\nBEGIN BULK\n$ a comment\n";
  d += card({"PARAM", "POST", "-1"});
  d += card({"GRID", "1", "", "0.", "0.", "0."});
  d += card({"GRID", "2", "0", "1.+0", "0.", "0."});
  d += card({"GRID", "3", "", "10.-1", ".1+1", ""});
  d += card({"GRID", "4", "", "0.", "1.0", "0.0"});
  d += card({"GRID", "5", "", "0.", "0.", "1.0D0"});
  d += card({"GRID", "6", "", "1.", "0.", "1."});
  d += card({"GRID", "7", "", "1.", "1.", "1."});
  d += card({"GRID", "8", "", "0.", "1.", "1."});
  d += card({"CQUAD4", "10", "1", "1", "4", "3", "2"});
  d += card({"CQUAD4", "11", "1", "1", "2", "6", "5"});
  d += card({"CQUAD4", "12", "1", "4", "8", "7", "3"});
  d += card({"CQUAD4", "13", "1", "1", "5", "8", "4"});
  d += card({"CQUAD4", "14", "1", "2", "3", "7", "6"});
  d += card({"CTRIA3", "20", "2", "5", "6", "7"});
  d += card({"CTRIA3", "21", "2", "5", "7", "8"});
  d += card({"PSHELL", "1", "1", "0.1"});
  d += card({"+", "", "1"});  // a continuation of PSHELL
  return d + "ENDDATA\nanything after ENDDATA is ignored\n";
}

void ExpectCube(const SurfaceMesh& m) {
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.component_names, (std::vector<std::string>{"pid1", "pid2"}));
  // CQUAD4 10 (G 1 4 3 2) split along its 1-3 diagonal: (1 4 3) and (1 3 2).
  const auto at = [&](int t, int k) { return m.vertices[m.triangles[t][k]]; };
  EXPECT_EQ(at(0, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(at(0, 1), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(at(0, 2), Eigen::Vector3d(1, 1, 0));  // GRID 3 from "10.-1", ".1+1"
  EXPECT_EQ(at(1, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(at(1, 1), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(at(1, 2), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(m.component[9], 0);
  EXPECT_EQ(m.component[10], 1);
  const MeshProperties p = ComputeMeshProperties(m);
  EXPECT_EQ(p.open_edges, 0u);
  EXPECT_EQ(p.nonmanifold_edges, 0u);
  EXPECT_NEAR(p.volume, 1.0, 1e-14);
  EXPECT_NEAR(p.wetted_area, 6.0, 1e-14);
}

TEST_F(MeshIo, NastranSmallField) { ExpectCube(ReadMesh(Write("cube.bdf", CubeDeck(Small)))); }

TEST_F(MeshIo, NastranFreeField) { ExpectCube(ReadMesh(Write("cube.nas", CubeDeck(Free)))); }

TEST_F(MeshIo, NastranShortFormRealsAndBlankPid) {
  std::string d = Small({"GRID", "1", "", "1.-3", "-2.5+2", "7.D1"});
  d += "GRID,2,,+1.5E+1,-.5,2\n";
  d += "GRID\t3\t\t0.\t1.\t-1.25-1\n";  // tabs: 8-column stops
  d += Small({"CTRIA3", "7", "", "1", "2", "3"});
  const SurfaceMesh m = ReadMesh(Write("short.dat", d), MeshFormat::kNastran, 0.0);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.vertices[0], Eigen::Vector3d(1e-3, -250, 70));
  EXPECT_EQ(m.vertices[1], Eigen::Vector3d(15, -0.5, 2));
  EXPECT_EQ(m.vertices[2], Eigen::Vector3d(0, 1, -0.125));
  EXPECT_EQ(m.component_names, std::vector<std::string>{"pid7"});  // blank PID = EID
}

// A structural model's GRID cards alone (the points of a lifting surface's mode): the cards the
// mesh reader refuses (CBAR, large-field cards other than GRID*) are skipped, the grids kept in the
// file's order with their lines; another CD system, GRID* and a file without grids are refused.
TEST_F(MeshIo, NastranGridsOfAStructuralModel) {
  std::string d = "SOL 103\nCEND\nBEGIN BULK\n";
  d += Small({"GRID", "7", "", "1.-3", "-2.5+2", "7.D1"});
  d += "GRID,3,,+1.5E+1,-.5,2\n";
  d += Small({"CBAR", "1", "1", "7", "3", "0.", "0.", "1."});
  d += "CQUAD4* 1               1               7               3\n";
  d += "GRID,4,0,1,2,3,0\n";
  const std::vector<NastranGrid> g = ReadNastranGrids(Write("model.bdf", d + "ENDDATA\n"));
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].id, 7);
  EXPECT_EQ(g[0].x, Eigen::Vector3d(1e-3, -250, 70));
  EXPECT_EQ(g[0].line, 4u);
  EXPECT_EQ(g[1].id, 3);
  EXPECT_EQ(g[1].x, Eigen::Vector3d(15, -0.5, 2));
  EXPECT_EQ(g[2].id, 4);
  auto message = [&](const std::string& deck) {
    try {
      ReadNastranGrids(Write("bad.bdf", deck));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(d + "GRID,5,,0,0,0,2\n").find("bad.bdf: line 9: GRID 5: displacement coordinate system CD='2'"),
            std::string::npos);
  EXPECT_NE(message(d + "GRID*   6\n").find("GRID* cards are not supported"), std::string::npos);
  EXPECT_NE(message("BEGIN BULK\nCBAR,1,1,7,3\n").find("no GRID cards"), std::string::npos);
  EXPECT_NE(message(d + "GRID,3,,0,0,0\n").find("duplicate GRID 3"), std::string::npos);
}

TEST_F(MeshIo, FormatNamesAndExtensions) {
  EXPECT_EQ(FormatFromName("STL"), MeshFormat::kStl);
  EXPECT_EQ(FormatFromName("tri"), MeshFormat::kCart3dTri);
  EXPECT_EQ(FormatFromName("nastran"), MeshFormat::kNastran);
  EXPECT_EQ(FormatFromName("bdf"), MeshFormat::kNastran);
  EXPECT_EQ(FormatFromName("nas"), MeshFormat::kNastran);
  EXPECT_THROW(FormatFromName("obj"), InputError);
  EXPECT_EQ(FormatFromPath("a/b.STL"), MeshFormat::kStl);
  EXPECT_EQ(FormatFromPath("b.tri"), MeshFormat::kCart3dTri);
  EXPECT_EQ(FormatFromPath("b.dat"), MeshFormat::kNastran);
  const std::string path = Write("mesh.obj", "v 0 0 0\n");
  EXPECT_ERROR_NAMES(path, ".obj");
  EXPECT_THROW(ReadMesh(Write("t.tri", kTetraTri), MeshFormat::kAuto, -1), InputError);
}

TEST_F(MeshIo, MissingEmptyAndDirectory) {
  EXPECT_ERROR_NAMES(Path("missing.stl"), "not found");
  EXPECT_ERROR_NAMES(Write("empty.stl", ""), "empty");
  fs::create_directories(Path("dir.stl"));
  EXPECT_ERROR_NAMES(Path("dir.stl"), "not a regular file");
  EXPECT_ERROR_NAMES(Write("zero.tri", "0 0\n"), "no triangles");
  EXPECT_ERROR_NAMES(Write("comments.bdf", "$ nothing\nBEGIN BULK\nENDDATA\n"), "no triangles");
}

TEST_F(MeshIo, TruncatedBinaryStlNamesRecord) {
  const std::string full = Path("full.stl");
  WriteStl(OgiveCylinder(), full, true);
  const std::string bytes = Slurp(full);
  EXPECT_ERROR_NAMES(Write("cut.stl", bytes.substr(0, 84 + 50 * 3 + 20)), "record 4 (byte offset 234)");
  EXPECT_ERROR_NAMES(Write("header.stl", bytes.substr(0, 60)), "byte offset 60");
  EXPECT_ERROR_NAMES(Write("long.stl", bytes + "xx"), "byte offset");
}

TEST_F(MeshIo, BinaryStlNanNamesRecordAndOffset) {
  const std::string path = Path("nan.stl");
  WriteStl(OgiveCylinder(), path, true);
  std::string bytes = Slurp(path);
  const float nan = std::nanf("");
  std::memcpy(&bytes[84 + 50 * 2 + 12 + 4], &nan, 4);  // record 3, first vertex, y
  Write("nan.stl", bytes);
  EXPECT_ERROR_NAMES(path, "record 3 (byte offset 200)");
}

const char* kStlMissingEndloop =
    "solid s\n"
    "facet normal 0 0 1\n"
    "  outer loop\n"
    "    vertex 0 0 0\n"
    "    vertex 1 0 0\n"
    "    vertex 0 1 0\n"
    "endfacet\n"
    "endsolid s\n";

TEST_F(MeshIo, AsciiStlErrorsNameLine) {
  EXPECT_ERROR_NAMES(Write("endloop.stl", kStlMissingEndloop), "line 7: expected 'endloop'");
  std::string text = kStlMissingEndloop;
  text.replace(text.find("1 0 0"), 5, "1 nan 0");
  EXPECT_ERROR_NAMES(Write("nan.stl", text), "line 5");
  text = kStlMissingEndloop;
  text.replace(text.find("0 1 0"), 5, "0 1 x");
  EXPECT_ERROR_NAMES(Write("word.stl", text), "line 6");
  EXPECT_ERROR_NAMES(Write("cut.stl", std::string(kStlMissingEndloop).substr(0, 60)), "line 5");
}

TEST_F(MeshIo, Cart3dTriErrorsNameLine) {
  std::string text = kTetraTri;
  text.replace(0, 3, "4 5");  // triangle 5 takes three component ids, the section then ends early
  EXPECT_ERROR_NAMES(Write("count.tri", text), "line 14");
  text = kTetraTri;
  text.replace(0, 3, "5 4");  // a vertex more: triangles are read as the fifth vertex
  EXPECT_ERROR_NAMES(Write("count2.tri", text), "line");
  text = kTetraTri;
  text.replace(text.find("1 2 4"), 5, "1 2 7");
  EXPECT_ERROR_NAMES(Write("range.tri", text), "line 7: triangle 2: vertex index 7 out of range 1..4");
  text = kTetraTri;
  text.replace(text.find("1.0 0.0"), 3, "NaN");
  EXPECT_ERROR_NAMES(Write("nan.tri", text), "line 3");
  text = kTetraTri;
  text += "3\n";
  EXPECT_ERROR_NAMES(Write("extra.tri", text), "line 14");
  text = kTetraTri;
  text.resize(text.size() - 2);  // three component ids for four triangles
  EXPECT_ERROR_NAMES(Write("comps.tri", text), "component");
  EXPECT_ERROR_NAMES(Write("huge.tri", "400000000 1\n0 0 0\n"), "line 1");
}

TEST_F(MeshIo, NastranErrorsNameLine) {
  const std::string cube = CubeDeck(Small);
  auto with = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string d = cube;
    d.replace(d.find(from), from.size(), to);
    return Write(name, d);
  };
  // Line numbers: executive/case control and BEGIN BULK 1-4, comment 5, PARAM 6, GRID 1-8 on
  // 7-14, CQUAD4 15-19, CTRIA3 20-21, PSHELL 22.
  EXPECT_ERROR_NAMES(with("unknown.bdf", "PSHELL  ", "CTRIA6  "), "line 22: unknown card 'CTRIA6'");
  EXPECT_ERROR_NAMES(with("nan.bdf", "1.0D0   ", "NaN     "), "line 11");
  EXPECT_ERROR_NAMES(with("cp.bdf", "GRID    2       0   ", "GRID    2       3   "), "line 8");
  EXPECT_ERROR_NAMES(with("cp.bdf", "GRID    2       0   ", "GRID    2       3   "), "CP=");
  EXPECT_ERROR_NAMES(with("range.bdf", "20      2       5 ", "20      2       99"), "line 20");
  EXPECT_ERROR_NAMES(with("dup.bdf", "GRID    8", "GRID    7"), "line 14: duplicate GRID 7");
  EXPECT_ERROR_NAMES(with("large.bdf", "GRID    8", "GRID*   8"), "line 14");
  EXPECT_ERROR_NAMES(with("word.bdf", "CQUAD4  12      1       4", "CQUAD4  12      1       x"), "line 17");
  EXPECT_ERROR_NAMES(Write("include.bdf", "INCLUDE 'mesh.bdf'\n"), "line 1: unknown card 'INCLUDE'");
  EXPECT_ERROR_NAMES(Write("cont.bdf", "+       1\n"), "line 1");
}

// ---------------------------------------------------------------------------------------------
// VTK legacy (.vtk) and XML PolyData (.vtp)
// ---------------------------------------------------------------------------------------------

// A unit cube (outward): the bottom face as one quad (0 3 2 1), the other faces as quads, except
// the top as two triangles; components 7 (quads) and 3 (top).
const char* kVtkCubePoints =
    "POINTS 8 double\n"
    "0 0 0  1 0 0  1 1 0\n"
    "0 1 0\n"
    "0 0 1 1 0 1 1 1 1 0 1 1\n";
const char* kVtkCubeClassic =
    "POLYGONS 7 33\n"
    "4 0 3 2 1\n"
    "4 0 1 5 4\n"
    "4 3 7 6 2\n"
    "4 0 4 7 3\n"
    "4 1 2 6 5\n"
    "3 4 5 6\n"
    "3 4 6 7\n";
const char* kVtkCubeComponents =
    "CELL_DATA 7\n"
    "NORMALS n float\n"
    "0 0 -1 0 -1 0 0 1 0 -1 0 0 1 0 0 0 0 1 0 0 1\n"
    "SCALARS component int 1\n"
    "LOOKUP_TABLE default\n"
    "7 7 7 7 7 3 3\n";

std::string VtkHeader(const char* version = "3.0") {
  return std::string("# vtk DataFile Version ") + version + "\nhypan test cube\nASCII\n";
}

void ExpectVtkCube(const SurfaceMesh& m, const std::vector<std::string>& names) {
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.component_names, names);
  const auto at = [&](int t, int k) { return m.vertices[m.triangles[t][k]]; };
  // Quad (0 3 2 1) split along its 0-2 diagonal: (0 3 2) and (0 2 1), as Nastran's CQUAD4.
  EXPECT_EQ(at(0, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(at(0, 1), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(at(0, 2), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(at(1, 0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(at(1, 1), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(at(1, 2), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(at(11, 2), Eigen::Vector3d(0, 1, 1));
  if (names.size() == 2) {
    EXPECT_EQ(m.component, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1}));
  }
  const MeshProperties p = ComputeMeshProperties(m);
  EXPECT_EQ(p.open_edges, 0u);
  EXPECT_EQ(p.nonmanifold_edges, 0u);
  EXPECT_NEAR(p.volume, 1.0, 1e-14);
  EXPECT_NEAR(p.wetted_area, 6.0, 1e-14);
}

// The same cube in VTK 5.1's OFFSETS / CONNECTIVITY layout.
std::string VtkCube51() {
  return VtkHeader("5.1") + "DATASET POLYDATA\n" + kVtkCubePoints +
         "POLYGONS 8 26\n"
         "OFFSETS vtktypeint64\n"
         "0 4 8 12 16 20 23 26\n"
         "CONNECTIVITY vtktypeint64\n"
         "0 3 2 1 0 1 5 4 3 7 6 2\n"
         "0 4 7 3 1 2 6 5 4 5 6 4 6 7\n";
}

std::string VtkCubeGrid() {
  return VtkHeader() + "DATASET UNSTRUCTURED_GRID\n" + kVtkCubePoints +
         "CELLS 9 38\n"
         "1 0\n"
         "4 0 3 2 1\n"
         "4 0 1 5 4\n"
         "4 3 7 6 2\n"
         "4 0 4 7 3\n"
         "4 1 2 6 5\n"
         "3 4 5 6\n"
         "2 0 6\n"
         "3 4 6 7\n"
         "CELL_TYPES 9\n"
         "1 9 9 9 9 9 5 3 5\n"
         "CELL_DATA 9\n"
         "SCALARS component int\n"
         "LOOKUP_TABLE default\n"
         "0 7 7 7 7 7 3 0 3\n"
         "POINT_DATA 8\n"
         "SCALARS temperature float 1\n"
         "LOOKUP_TABLE default\n"
         "1 2 3 4 5 6 7 8\n";
}

TEST_F(MeshIo, VtkLegacyPolydataClassicAndOffsetsLayoutsAgree) {
  const std::string classic = VtkHeader() + "DATASET POLYDATA\n" + kVtkCubePoints + kVtkCubeClassic;
  const SurfaceMesh a = ReadMesh(Write("classic.vtk", classic));
  ExpectVtkCube(a, {"vtk"});
  const SurfaceMesh b = ReadMesh(Write("v51.VTK", VtkCube51()));
  ExpectVtkCube(b, {"vtk"});
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.component, b.component);
}

TEST_F(MeshIo, VtkLegacyComponentScalarsAndSkippedSections) {
  // FIELD data before the points, VERTICES / LINES cells (numbered before the polygons in the
  // cell data), other attributes around the component array, an unknown trailing section.
  std::string vectors;
  for (int i = 0; i < 27; ++i) vectors += "0 ";
  const std::string full = VtkHeader() + "DATASET POLYDATA\nFIELD FieldData 1\nTIME 1 1 double\n0.5\n" +
                           kVtkCubePoints + "VERTICES 1 2\n1 0\nLINES 1 3\n2 0 6\n" + kVtkCubeClassic +
                           "CELL_DATA 9\n"
                           "SCALARS area float 1\nLOOKUP_TABLE default\n0 0 1 1 1 1 1 0.5 0.5\n"
                           "SCALARS component int 1\nLOOKUP_TABLE default\n"
                           "0 0 7 7 7 7 7 3 3\n"
                           "VECTORS v double\n" +
                           vectors + "\nPOINT_DATA 8\nSOMETHING_NEW 3\n";
  ExpectVtkCube(ReadMesh(Write("comp.vtk", full)), {"comp7", "comp3"});
  ExpectVtkCube(
      ReadMesh(Write("comp51.vtk", VtkCube51() + "CELL_DATA 7\nSCALARS component int 1\nLOOKUP_TABLE default\n"
                                                 "7 7 7 7 7 3 3\n")),
      {"comp7", "comp3"});
  ExpectVtkCube(ReadMesh(Write("normals.vtk", VtkHeader() + "DATASET POLYDATA\n" + kVtkCubePoints + kVtkCubeClassic +
                                                  kVtkCubeComponents)),
                {"comp7", "comp3"});
}

TEST_F(MeshIo, VtkLegacyUnstructuredGridTrianglesAndQuads) {
  ExpectVtkCube(ReadMesh(Write("grid.vtk", VtkCubeGrid())), {"comp7", "comp3"});
  // The 5.1 layout of the same cells.
  std::string text = VtkCubeGrid();
  const std::size_t from = text.find("CELLS"), to = text.find("CELL_TYPES");
  text.replace(from, to - from,
               "CELLS 10 29\nOFFSETS vtktypeint64\n0 1 5 9 13 17 21 24 26 29\n"
               "CONNECTIVITY vtktypeint64\n0 0 3 2 1 0 1 5 4 3 7 6 2 0 4 7 3 1 2 6 5 4 5 6 0 6 4 6 7\n");
  ExpectVtkCube(ReadMesh(Write("grid51.vtk", text), MeshFormat::kVtkLegacy), {"comp7", "comp3"});
}

SurfaceMesh TwoComponentMesh() {
  // A tetrahedron-like closed body: "wing" (3 triangles, not all first) and "base" (1), vertices
  // in the order the triangles first use them (what welding keeps).
  SurfaceMesh m;
  m.AddVertex({0.1, 0.2, 0.3});
  m.AddVertex({1.0 / 3.0, 0, 0});
  m.AddVertex({0, 2.0 / 7.0, 0});
  m.AddVertex({0, 0, 1e-3 + 1e-17});
  const int base = m.ComponentId("base");
  const int wing = m.ComponentId("wing");
  m.AddTriangle(0, 1, 2, wing);
  m.AddTriangle(0, 3, 1, base);
  m.AddTriangle(0, 2, 3, wing);
  m.AddTriangle(1, 3, 2, wing);
  return m;
}

TEST_F(MeshIo, VtpRoundTripThroughWriteVtp) {
  const SurfaceMesh m = TwoComponentMesh();
  const std::string path = Path("mesh.vtp");
  const std::vector<double> cp = {0.1, 0.2, 0.3, 0.4};
  hypan::batch::WriteVtp(m, path, {{"Cp M=2", &cp}});
  const SurfaceMesh r = ReadMesh(path);
  EXPECT_EQ(r.vertices, m.vertices);  // %.17g: exact
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_EQ(r.component, m.component);
  EXPECT_EQ(r.component_names, m.component_names);
  EXPECT_FALSE(r.mirror_y);
  // A parametric body with several components, too.
  const SurfaceMesh body = OgiveCylinder();
  hypan::batch::WriteVtp(body, path);
  const SurfaceMesh rb = ReadMesh(path, MeshFormat::kVtp);
  EXPECT_EQ(rb.component_names, body.component_names);
  ASSERT_EQ(rb.triangles.size(), body.triangles.size());
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) ASSERT_EQ(rb.vertices[rb.triangles[t][k]], body.vertices[body.triangles[t][k]]);
    ASSERT_EQ(rb.component[t], body.component[t]);
  }
  // Names with spaces (STL solid names may have them), "--" (which would end an XML comment), '%'
  // and a non-ASCII byte: written percent-encoded, read back as they were.
  SurfaceMesh named = TwoComponentMesh();
  named.component_names = {"left wing", "a--b%20\xC3\xA9"};
  hypan::batch::WriteVtp(named, path);
  EXPECT_EQ(ReadMesh(path).component_names, named.component_names);
}

// Hand-written .vtp: a quad and a triangle, two Pieces, no component names comment.
const char* kVtpTwoPieces = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="4" NumberOfPolys="1">
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">99</Value>
          </InformationKey>
          0 0 0 1 0 0 1 1 0 0 1 0
        </DataArray>
      </Points>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
      </Polys>
      <CellData><DataArray type="Int32" Name="component" format="ascii">5</DataArray></CellData>
    </Piece>
    <Piece NumberOfPoints="3" NumberOfPolys="1" NumberOfVerts="1">
      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 1 1 0 1 0 1 1</DataArray></Points>
      <Verts>
        <DataArray type="Int32" Name="connectivity" format="ascii">0</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">1</DataArray>
      </Verts>
      <Polys>
        <DataArray type="Int64" Name="offsets" format="ascii">3</DataArray>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>
      </Polys>
      <CellData><DataArray type="Int32" Name="component" format="ascii">9 2</DataArray></CellData>
    </Piece>
  </PolyData>
</VTKFile>
)";

TEST_F(MeshIo, VtpPiecesQuadsAndComponentIds) {
  const SurfaceMesh m = ReadMesh(Write("pieces.vtp", kVtpTwoPieces), MeshFormat::kAuto, 0.0);
  ASSERT_EQ(m.vertices.size(), 7u);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.vertices[m.triangles[2][1]], Eigen::Vector3d(1, 0, 1));
  EXPECT_EQ(m.component_names, (std::vector<std::string>{"comp5", "comp2"}));
  EXPECT_EQ(m.component, (std::vector<int>{0, 0, 1}));
  // Without the component arrays: one component "vtp".
  std::string text = kVtpTwoPieces;
  for (std::size_t at; (at = text.find("<CellData>")) != std::string::npos;) {
    text.erase(at, text.find("</CellData>") + 11 - at);
  }
  EXPECT_EQ(ReadMesh(Write("plain.vtp", text)).component_names, std::vector<std::string>{"vtp"});
}

TEST_F(MeshIo, VtkFormatNamesAndExtensions) {
  EXPECT_EQ(FormatFromName("VTK"), MeshFormat::kVtkLegacy);
  EXPECT_EQ(FormatFromName("vtp"), MeshFormat::kVtp);
  EXPECT_EQ(FormatFromPath("a/b.vtk"), MeshFormat::kVtkLegacy);
  EXPECT_EQ(FormatFromPath("b.VtP"), MeshFormat::kVtp);
  EXPECT_ERROR_NAMES(Write("mesh.vtu", "<VTKFile/>"), ".vtu");
}

// Errors name the file and the line.
TEST_F(MeshIo, VtkLegacyErrorsNameLine) {
  const std::string head = VtkHeader() + "DATASET POLYDATA\n";  // lines 1-4; POINTS on 5
  const std::string classic = head + kVtkCubePoints + kVtkCubeClassic;
  auto with = [&](const std::string& name, std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return Write(name, text);
  };
  EXPECT_ERROR_NAMES(Write("cut.vtk", head + "POINTS 8 float\n0 0 0 1 0 0\n1 1"),
                     "line 7: file ends while reading point 2");
  EXPECT_ERROR_NAMES(with("nan.vtk", classic, "0 1 0\n", "0 nan 0\n"), "line 7: point 3: 'nan' is not a finite number");
  EXPECT_ERROR_NAMES(with("word.vtk", classic, "0 1 0\n", "0 1 x\n"), "line 7");
  EXPECT_ERROR_NAMES(with("range.vtk", classic, "4 0 1 5 4", "4 0 1 5 8"),
                     "line 11: cell 1: point index 8 out of range 0..7");
  EXPECT_ERROR_NAMES(with("neg.vtk", classic, "4 0 1 5 4", "4 0 1 -5 4"), "line 11");
  EXPECT_ERROR_NAMES(with("five.vtk", classic, "POLYGONS 7 33\n4 0 3 2 1", "POLYGONS 7 34\n5 0 3 2 1 6"),
                     "line 10: cell 0 is a polygon of 5 points");
  EXPECT_ERROR_NAMES(with("size.vtk", classic, "POLYGONS 7 33", "POLYGONS 7 34"), "declares size 34");
  EXPECT_ERROR_NAMES(with("count.vtk", classic, "POLYGONS 7 33", "POLYGONS 8 33"), "line 17");
  EXPECT_ERROR_NAMES(with("binary.vtk", classic, "ASCII", "BINARY"),
                     "line 3: legacy binary VTK is not read: save as ASCII or .vtp");
  EXPECT_ERROR_NAMES(with("magic.vtk", classic, "# vtk", "# vtq"), "line 1");
  EXPECT_ERROR_NAMES(with("grid.vtk", classic, "POLYDATA", "STRUCTURED_GRID"), "line 4: DATASET 'STRUCTURED_GRID'");
  EXPECT_ERROR_NAMES(with("strips.vtk", classic, "POLYGONS 7 33", "TRIANGLE_STRIPS 1 4\n3 0 1 2\nPOLYGONS 7 33"),
                     "line 9: TRIANGLE_STRIPS");
  EXPECT_ERROR_NAMES(Write("huge.vtk", head + "POINTS 400000000 float\n0 0 0\n"), "line 5");
  EXPECT_ERROR_NAMES(Write("nopolys.vtk", head + kVtkCubePoints), "no POLYGONS");
  EXPECT_ERROR_NAMES(
      Write("comps.vtk", classic + "CELL_DATA 7\nSCALARS component int 1\nLOOKUP_TABLE default\n7 7 7\n"),
      "line 21: file ends where component id 3 of 7");
  // The 5.1 layout and the unstructured grid.
  EXPECT_ERROR_NAMES(with("offsets.vtk", VtkCube51(), "0 4 8 12 16 20 23 26", "0 4 8 12 16 20 26 23"),
                     "line 11: POLYGONS offset 7 = 23 is out of order");
  EXPECT_ERROR_NAMES(with("conn.vtk", VtkCube51(), "1 2 6 5 4 5 6", "1 2 6 5 4 9 6"),
                     "line 14: cell 5: point index 9 out of range");
  const std::string grid = VtkCubeGrid();  // CELLS on line 9, CELL_TYPES values on line 20
  EXPECT_ERROR_NAMES(with("tetra.vtk", grid, "1 9 9 9 9 9 5 3 5", "1 9 9 10 9 9 5 3 5"),
                     "line 20: cell 3 has VTK cell type 10 (tetrahedron)");
  EXPECT_ERROR_NAMES(with("type.vtk", grid, "1 9 9 9 9 9 5 3 5", "1 9 9 9 9 9 9 3 5"),
                     "line 16: cell 6 of type 9 has 3 points");
  EXPECT_ERROR_NAMES(with("types.vtk", grid, "CELL_TYPES 9\n1 9 9 9 9 9 5 3 5", "CELL_TYPES 8\n1 9 9 9 9 9 5 3"),
                     "CELL_TYPES has 8 entries for 9 cells");
  EXPECT_ERROR_NAMES(with("celldata.vtk", grid, "CELL_DATA 9", "CELL_DATA 8"), "CELL_DATA has 8 values for 9 cells");
}

TEST_F(MeshIo, VtpErrorsNameLine) {
  const std::string path = Path("ok.vtp");
  hypan::batch::WriteVtp(TwoComponentMesh(), path);
  const std::string good = Slurp(path);
  // WriteVtp's layout: Points DataArray on line 6 (values 7-10), connectivity values 15-18,
  // offsets 21-24, component ids 41-44.
  auto with = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return Write(name, text);
  };
  EXPECT_ERROR_NAMES(with("appended.vtp", "format=\"ascii\">\n0.1", "format=\"appended\" offset=\"0\">\n0.1"),
                     "line 6: DataArray format 'appended': only ASCII DataArrays are read");
  EXPECT_ERROR_NAMES(with("binary.vtp", "format=\"ascii\">\n0.1", "format=\"binary\">\n0.1"),
                     "only ASCII DataArrays are read: save the file with data mode ASCII");
  EXPECT_ERROR_NAMES(with("zlib.vtp", "byte_order", "compressor=\"vtkZLibDataCompressor\" byte_order"),
                     "line 2: compressed file");
  EXPECT_ERROR_NAMES(
      with("appdata.vtp", "</VTKFile>", "<AppendedData encoding=\"raw\">_\x01\x02</AppendedData></VTKFile>"),
      "AppendedData: only ASCII");
  EXPECT_ERROR_NAMES(with("broken.vtp", "</Points>", "</Pointz>"), "line 12: XML error: mismatched tag");
  EXPECT_ERROR_NAMES(Write("cut.vtp", good.substr(0, good.find("<Polys>"))), "XML error");
  EXPECT_ERROR_NAMES(with("nan.vtp", "0.10000000000000001 0.20000000000000001", "0.10000000000000001 nan"),
                     "line 7: Points: 'nan' is not a finite number");
  EXPECT_ERROR_NAMES(with("range.vtp", "0 3 1\n", "0 3 4\n"), "line 16: connectivity: point index 4 out of range 0..3");
  EXPECT_ERROR_NAMES(with("five.vtp", "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n3\n6\n9\n12\n",
                          "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n3\n3\n9\n12\n"),
                     "line 22: polygon 1 has 0 points");
  EXPECT_ERROR_NAMES(with("short.vtp", "NumberOfPoints=\"4\"", "NumberOfPoints=\"5\""),
                     "line 6: the Points DataArray has 12 values, the Piece needs 15");
  EXPECT_ERROR_NAMES(with("ugrid.vtp", "type=\"PolyData\"", "type=\"UnstructuredGrid\""), "line 2: VTKFile type");
  EXPECT_ERROR_NAMES(
      with("comps.vtp", "Name=\"component\" format=\"ascii\">\n1\n0\n", "Name=\"component\" format=\"ascii\">\n0\n"),
      "component DataArray has 3 values, the Piece needs 4");
}

// ---------------------------------------------------------------------------------------------
// Randomized corruption
// ---------------------------------------------------------------------------------------------

std::string Mutate(std::string s, std::mt19937& rng, std::string& what) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  static const std::vector<std::string> kTokens = {
      "nan", "inf", "-inf", "-1", "0", "99999999999", "1e308", "-1e308", "abc", "", "1.-3", "+", "-", ",", "$",
      "GRID", "CQUAD4", "endloop", "facet", "solid", "2147483647", "4294967297", "1e-320", "\t", "\n", "+5",
      "0x10", ".", "e5", "1..2"};
  switch (pick(5)) {
    case 0: {
      const std::size_t n = pick(s.size() + 1);
      what = "truncate at " + std::to_string(n);
      s.resize(n);
      break;
    }
    case 1: {
      const std::size_t flips = 1 + pick(4);
      what = "flip " + std::to_string(flips) + " bytes";
      for (std::size_t i = 0; i < flips && !s.empty(); ++i) s[pick(s.size())] = static_cast<char>(pick(256));
      break;
    }
    case 2: case 3: {  // replace a token (whitespace or comma separated)
      std::vector<std::pair<std::size_t, std::size_t>> tokens;
      for (std::size_t i = 0; i < s.size();) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        const std::size_t b = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != ',') ++i;
        if (i > b) tokens.emplace_back(b, i - b);
        if (i < s.size() && s[i] == ',') ++i;
      }
      if (tokens.empty()) break;
      const auto [b, n] = tokens[pick(tokens.size())];
      const std::string& to = kTokens[pick(kTokens.size())];
      what = "replace '" + s.substr(b, n) + "' at " + std::to_string(b) + " by '" + to + "'";
      s.replace(b, n, to);
      break;
    }
    default: {  // duplicate or delete a line
      std::vector<std::size_t> starts = {0};
      for (std::size_t i = 0; i < s.size(); ++i) if (s[i] == '\n') starts.push_back(i + 1);
      const std::size_t l = pick(starts.size());
      const std::size_t end = l + 1 < starts.size() ? starts[l + 1] : s.size();
      const std::string line = s.substr(starts[l], end - starts[l]);
      const bool dup = pick(2);
      what = (dup ? "duplicate line " : "delete line ") + std::to_string(l + 1);
      if (dup) s.insert(starts[l], line);
      else s.erase(starts[l], end - starts[l]);
    }
  }
  return s;
}

void ExpectValid(const SurfaceMesh& m, const std::string& what) {
  ASSERT_FALSE(m.triangles.empty()) << what;
  ASSERT_EQ(m.component.size(), m.triangles.size()) << what;
  for (const auto& v : m.vertices) ASSERT_TRUE(v.allFinite()) << what;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int i : m.triangles[t]) ASSERT_TRUE(i >= 0 && i < static_cast<int>(m.vertices.size())) << what;
    ASSERT_TRUE(m.component[t] >= 0 && m.component[t] < static_cast<int>(m.component_names.size())) << what;
  }
}

TEST_F(MeshIo, RandomCorruptionGivesValidMeshOrInputError) {
  BodySpec small = hypan::testing_support::OgiveCylinder(3, 1, 5);
  small.axial_panels = 4;
  small.circumferential_panels = 6;
  const SurfaceMesh body = MakeBody(small);
  WriteStl(body, Path("a.stl"), false);
  WriteStl(body, Path("b.stl"), true);
  std::string tri_no_comp = kTetraTri;
  tri_no_comp.resize(tri_no_comp.find("1\n1\n2\n2\n"));
  const std::vector<std::pair<std::string, std::string>> valid = {
      {"a.stl", Slurp(Path("a.stl"))}, {"b.stl", Slurp(Path("b.stl"))}, {"c.tri", kTetraTri},
      {"d.tri", tri_no_comp},          {"e.bdf", CubeDeck(Small)},      {"f.nas", CubeDeck(Free)},
      {"g.vtk", VtkCubeGrid()},        {"h.vtk", VtkCube51()},          {"i.vtp", kVtpTwoPieces}};
  std::mt19937 rng(20240607);
  int read_ok = 0, rejected = 0;
  for (const auto& [name, content] : valid) {
    ASSERT_NO_THROW(ReadMesh(Write(name, content))) << name;
    for (int i = 0; i < 250; ++i) {
      std::string what, what2;
      std::string bad = Mutate(content, rng, what);
      if (i % 5 == 4) {  // some double mutations
        bad = Mutate(bad, rng, what2);
        what += ", then " + what2;
      }
      what = name + " #" + std::to_string(i) + ": " + what;
      const std::string path = Write(name, bad);
      try {
        ExpectValid(ReadMesh(path), what);
        ++read_ok;
      } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "mesh") << what;
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << what << ": " << e.what();
        ++rejected;
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": unexpected exception " << e.what();
      } catch (...) {
        ADD_FAILURE() << what << ": unexpected non-std exception";
      }
    }
  }
  std::printf("random corruption: %d read as valid meshes, %d rejected with InputError\n", read_ok, rejected);
  EXPECT_GT(rejected, 500);
  EXPECT_GT(read_ok, 50);
}

}  // namespace
}  // namespace hypan::engine
