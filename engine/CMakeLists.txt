# hypan::engine — geometry, panels, solvers, loads, cone theory, corrections.
add_library(hypan_engine STATIC
  src/perfect_gas.cpp
  src/blunt_faces.cpp
  src/taylor_maccoll.cpp
  src/cone_incidence.cpp
  src/cone_rate.cpp
  src/cone_loads.cpp
  src/cone_linear.cpp
  src/cone_table.cpp
  src/cone_theory.cpp
  src/surface_mesh.cpp
  src/mesh_io.cpp
  src/vtk_legacy_reader.cpp
  src/vtp_reader.cpp
  src/bodies.cpp
  src/panels.cpp
  src/domain_of_dependence.cpp
  src/mesh_checks.cpp
  src/block_solver.cpp
  src/loads.cpp
  src/influence_assembly.cpp
  src/planar_quads.cpp
  src/steady_linear.cpp
  src/surface_fields.cpp
  src/harmonic_assembly.cpp
  src/motion.cpp
  src/unsteady_linear.cpp
  src/unsteady_loads.cpp
  src/equivalent_mach.cpp
  src/shock_expansion.cpp
  src/unified_model.cpp
  src/method_defaults.cpp
  src/panel_analysis.cpp
)
add_library(hypan::engine ALIAS hypan_engine)
target_include_directories(hypan_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(hypan_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(hypan_engine PUBLIC hypan::kernels Eigen3::Eigen PRIVATE hypan::options fmt::fmt OpenMP::OpenMP_CXX embree
                                           EXPAT::EXPAT)
