# hypan::engine, one library in folders by concern (public headers under include/hypan/engine/<concern>/,
# private ones beside the sources in src/<concern>/):
#   core/        errors, free-stream axes, the choices of linear theory, large arrays
#   gas/         perfect-gas relations, the Taylor-Maccoll cone flow, the 1976 standard atmosphere
#   cone/        exact and linear cone theory: incidence, pitch rate, loads, tables
#   geometry/    surface meshes and their I/O, parametric bodies, panels, planar quads, mesh checks
#   solver/      the block-triangular solver
#   panel/       the linear supersonic panel method: domain of dependence, influence, steady and
#                harmonic models, motions, loads, surface fields
#   hypersonic/  the unified model's correction: equivalent Mach numbers, shock-expansion, blunt faces,
#                the automatic method choices
#   viscous/     skin friction of a flight condition: flat-plate laws, running lengths, wall shear;
#                the base-pressure correlation; the displacement thickness and displacement body
#   lifting/     thin lifting surfaces: planforms, their diaphragm, the linear supersonic lifting pressure,
#                modes given at points (the surface spline),
#                the exact flat plate and the per-side hypersonic correction
#   panel_analysis.h  the analysis API that runs them for one body
add_library(hypan_engine STATIC
  src/core/flow_axes.cpp
  src/core/large_block_cache.cpp
  src/gas/perfect_gas.cpp
  src/gas/taylor_maccoll.cpp
  src/gas/standard_atmosphere.cpp
  src/cone/cone_incidence.cpp
  src/cone/cone_rate.cpp
  src/cone/cone_loads.cpp
  src/cone/cone_linear.cpp
  src/cone/cone_table.cpp
  src/cone/cone_theory.cpp
  src/geometry/surface_mesh.cpp
  src/geometry/mesh_io.cpp
  src/geometry/vtk_legacy_reader.cpp
  src/geometry/vtp_reader.cpp
  src/geometry/bodies.cpp
  src/geometry/panels.cpp
  src/geometry/planar_quads.cpp
  src/geometry/mesh_checks.cpp
  src/solver/block_solver.cpp
  src/panel/domain_of_dependence.cpp
  src/panel/influence_assembly.cpp
  src/panel/harmonic_assembly.cpp
  src/panel/steady_linear.cpp
  src/panel/surface_fields.cpp
  src/panel/motion.cpp
  src/panel/unsteady_linear.cpp
  src/panel/loads.cpp
  src/panel/unsteady_loads.cpp
  src/hypersonic/equivalent_mach.cpp
  src/hypersonic/shock_expansion.cpp
  src/hypersonic/unified_model.cpp
  src/hypersonic/blunt_faces.cpp
  src/hypersonic/method_defaults.cpp
  src/viscous/skin_friction.cpp
  src/viscous/surface_friction.cpp
  src/viscous/boundary_layer_model.cpp
  src/viscous/base_pressure.cpp
  src/viscous/viscous_crossflow.cpp
  src/viscous/displacement_body.cpp
  src/viscous/vertex_graph.cpp
  src/lifting/planar_lifting_surface.cpp
  src/lifting/planform_layout.cpp
  src/lifting/flat_plate.cpp
  src/lifting/surface_correction.cpp
  src/lifting/lifting_surface_friction.cpp
  src/lifting/surface_mode.cpp
  src/lifting/slender_interference.cpp
  src/panel_analysis.cpp
)
add_library(hypan::engine ALIAS hypan_engine)
target_include_directories(hypan_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(hypan_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(hypan_engine PUBLIC hypan::kernels Eigen3::Eigen PRIVATE hypan::options fmt::fmt OpenMP::OpenMP_CXX embree
                                           EXPAT::EXPAT)
