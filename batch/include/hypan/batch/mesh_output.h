#pragma once
// `hypan mesh` outputs: the geometric summary (table / JSON) and the paneled surface as a VTK
// XML PolyData file (.vtp) for ParaView.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hypan/engine/geometry/surface_mesh.h"

namespace hypan::batch {

nlohmann::json MeshSummaryJson(const engine::SurfaceMesh& mesh, const engine::MeshProperties& p);
std::string MeshSummaryTable(const engine::SurfaceMesh& mesh, const engine::MeshProperties& p);

// [body] kind = "none": the [[surface]] tables' planforms (area of all `count` surfaces, span of
// one, mean aerodynamic chord, sweep, surface panels; the diaphragm is laid out per Mach number).
struct SurfaceSpec;
nlohmann::json SurfaceSummaryJson(const std::vector<SurfaceSpec>& surfaces);
std::string SurfaceSummaryTable(const std::vector<SurfaceSpec>& surfaces);

// Points, triangles and per-panel normal, area and component id; written to a temporary file
// and renamed, so a reader never sees a partial file. Throws std::runtime_error naming the path.
// `cell_arrays` adds named per-panel arrays (e.g. the Cp of each case): `components` values per
// panel (1: a scalar, 3: a vector).
struct CellArray {
  std::string name;
  const std::vector<double>* values;
  int components = 1;
};
void WriteVtp(const engine::SurfaceMesh& mesh, const std::string& path, const std::vector<CellArray>& cell_arrays = {});

// Before any work: `path` (given by `option`, e.g. "--cp") can be written — not empty, not an
// existing folder or device, in an existing writable folder. Throws JobError naming both.
void CheckOutputPath(const std::string& path, const std::string& option);

// The format of an output file by its extension (case-insensitive): ".vtp" (VTK XML PolyData)
// or, with `stl_too`, ".stl" (ASCII STL, one solid per component). Any other name is refused with
// a JobError naming `option`, so that no file holds a format its name does not say.
enum class MeshFileFormat { kVtp, kStl };
MeshFileFormat OutputFormat(const std::string& path, const std::string& option, bool stl_too);

// Writes `text` to `path` atomically (temporary file in the same folder, then rename).
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace hypan::batch
