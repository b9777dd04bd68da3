#pragma once
// Surface-mesh import (STL ascii/binary, Cart3D .tri, Nastran bulk data, legacy VTK ASCII .vtk,
// VTK XML PolyData .vtp) and STL export.
//
// Every malformed input throws InputError with field "mesh" and a message that names the file
// and the place: "line N" for text formats, "record N (byte offset B)" for binary STL. Readers
// never return non-finite coordinates or out-of-range indices.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/geometry/surface_mesh.h"

namespace hypan::engine {

enum class MeshFormat { kAuto, kStl, kCart3dTri, kNastran, kVtkLegacy, kVtp };

// "auto", "stl", "tri" (or "cart3d"), "nastran" / "bdf" / "nas", "vtk", "vtp"; case-insensitive.
// Throws InputError("format") for any other name.
MeshFormat FormatFromName(const std::string& name);

// By extension: .stl, .tri, .bdf / .nas / .dat, .vtk, .vtp (case-insensitive).
// Throws InputError("mesh") naming the file when the extension says nothing.
MeshFormat FormatFromPath(const std::string& path);

// Reads a mesh and welds vertices closer than weld_tolerance_relative times the bounding-box
// diagonal (STL stores every facet's corners separately; welding restores connectivity and
// drops triangles that collapse). Components:
//   STL       one per solid, named by the solid name ("stl" when unnamed, and for binary STL);
//   .tri      "comp<id>" from the optional per-triangle component section ("comp1" if absent);
//   Nastran   "pid<N>" from the element property id (PID; blank PID defaults to the EID);
//   .vtk      "comp<id>" from a CELL_DATA "SCALARS component <int type> 1" array, else one "vtk";
//   .vtp      from a CellData DataArray Name="component" (integer ids): named by hypan's comment
//             "<!-- components: name0 name1 ... -->" (WriteVtp's; names without spaces) when it
//             names every id, else "comp<id>"; one "vtp" without the array.
// Nastran CQUAD4 G1 G2 G3 G4 becomes (G1 G2 G3) and (G1 G3 G4): split along the 1-3 diagonal;
// VTK quads (p0 p1 p2 p3) likewise become (p0 p1 p2) and (p0 p2 p3).
// Orientation is kept as stored (STL/.tri/VTK vertex order, Nastran G1->G2->G3 right-hand rule).
//
// Legacy .vtk: ASCII only (BINARY is refused), DATASET POLYDATA (POINTS, POLYGONS; VERTICES and
// LINES skipped, TRIANGLE_STRIPS refused) or UNSTRUCTURED_GRID (POINTS, CELLS, CELL_TYPES: 5
// triangle, 9 quad, 7 polygon of 3 or 4 points; vertex/line types 1-4 skipped; any other type
// refused), cells in the classic "n i0 i1 ..." layout or VTK 5.1's OFFSETS/CONNECTIVITY. Polygons
// of more than 4 points are refused (triangulate first). FIELD, METADATA and the other CELL_DATA /
// POINT_DATA attributes are skipped; reading stops at an unknown section once the geometry is read.
// .vtp: VTKFile type="PolyData", one or more Pieces, ASCII DataArrays only (format="binary" or
// "appended", compressor= and AppendedData are refused), Polys of 3 or 4 points (Verts and Lines
// ignored, Strips refused). A .vtp that hypan wrote reads back to the same vertices (%.17g),
// triangles and components; a half body (mirror_y) is written as its stored half, so it reads
// back as that half alone, an open mesh with mirror_y false. Cell numbers in VTK messages count
// from 0, as VTK does.
SurfaceMesh ReadMesh(const std::string& path, MeshFormat format = MeshFormat::kAuto,
                     double weld_tolerance_relative = 1e-9);

// The GRID cards of a Nastran bulk-data file, every other card skipped: a structural model's
// points (for the modes of lifting surfaces), in the file's order. Small or free field; the basic
// coordinate system only (CP and CD blank or 0). Throws InputError naming the file and line for a
// GRID* (large field), another system, a duplicate id, or a file without GRID cards.
struct NastranGrid {
  long long id = 0;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  std::size_t line = 0;
};
std::vector<NastranGrid> ReadNastranGrids(const std::string& path);

// Writes an STL file atomically (temporary file in the same directory, then rename). ASCII
// writes one solid per component with shortest round-trip decimal doubles (exact re-read);
// binary writes little-endian float32 and loses the component names. Throws InputError("mesh")
// for a mesh with bad indices or non-finite vertices, std::runtime_error when writing fails.
void WriteStl(const SurfaceMesh& mesh, const std::string& path, bool binary);

}  // namespace hypan::engine
