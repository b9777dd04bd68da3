# Test suite: GoogleTest executables registered per TEST with labels
#   unit        fast checks of one component
#   validation  comparisons with exact or published references
#   slow        long runs, excluded from the sanitizer build
#   bench       the performance-ratio regression check (bench/compare)
include(GoogleTest)

function(hypan_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hypan::batch hypan::options GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HYPAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/engine/src)  # tests may use the engine's private headers
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

hypan_add_gtest(kernels_unit_tests unit
  unit/ode_test.cpp
  unit/roots_test.cpp
  unit/cubic_interpolation_test.cpp
  unit/plate_spline_test.cpp
  unit/pressure_rules_test.cpp
  unit/supersonic_influence_test.cpp
  unit/supersonic_influence_batch_test.cpp
  unit/harmonic_influence_test.cpp)
hypan_add_gtest(engine_unit_tests unit
  unit/perfect_gas_test.cpp
  unit/cone_loads_test.cpp
  unit/cone_table_test.cpp
  unit/bodies_test.cpp
  unit/mesh_io_test.cpp
  unit/panels_test.cpp
  unit/planar_quads_test.cpp
  unit/large_array_test.cpp
  unit/shock_expansion_test.cpp
  unit/mesh_checks_test.cpp
  unit/loads_test.cpp
  unit/motion_test.cpp
  unit/flat_plate_test.cpp
  unit/slender_interference_test.cpp
  unit/viscous_crossflow_test.cpp)
hypan_add_gtest(batch_unit_tests unit
  unit/job_test.cpp
  unit/cone_cases_test.cpp
  unit/job_mesh_test.cpp
  unit/hdf5_results_test.cpp)
hypan_add_gtest(cone_validation_tests validation
  validation/taylor_maccoll_sp3004_test.cpp
  validation/cone_incidence_sp3007_test.cpp
  validation/cone_limits_test.cpp
  validation/cone_rate_test.cpp
  validation/cone_linear_test.cpp
  validation/domain_of_dependence_test.cpp
  validation/block_solver_test.cpp)
hypan_add_gtest(panel_validation_tests validation
  validation/steady_linear_test.cpp
  validation/unsteady_linear_test.cpp
  validation/equivalent_mach_test.cpp
  validation/unified_model_test.cpp
  validation/blunt_faces_test.cpp
  validation/skin_friction_test.cpp
  validation/displacement_test.cpp
  validation/lifting_surface_test.cpp
  validation/tandem_surface_test.cpp
  validation/panel_analysis_test.cpp)

# The command line, exercised as a user would (exit codes, stdout/stderr, JSON keys).
add_test(NAME cli_contract
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py
                 $<TARGET_FILE:hypan> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_contract PROPERTIES LABELS cli)  # the command as a user runs it, end to end

# The post-processing script that draws the cone-theory validation plots (few points, temp dir).
add_test(NAME python_cone_derivatives
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/cone_derivatives.py
                 --hypan $<TARGET_FILE:hypan> --out ${CMAKE_CURRENT_BINARY_DIR}/validation_smoke --points 6)
set_tests_properties(python_cone_derivatives PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "wrote .*cone_cn_alpha.png")

# The lifting-surface report (python/lifting_surface_validation.py) into a temporary folder: its
# plots and tables from hypan run --json (about 45 s; slow: not under the sanitizers).
add_test(NAME python_lifting_surface_validation
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/lifting_surface_validation.py
                 --hypan $<TARGET_FILE:hypan> --out ${CMAKE_CURRENT_BINARY_DIR}/validation_lifting)
set_tests_properties(python_lifting_surface_validation PROPERTIES LABELS "validation;slow"
                     PASS_REGULAR_EXPRESSION "wrote .*lifting_surfaces.md")

# The independent 3-D space-marching Euler reference (python/space_marching_euler.py): its coarse
# self-check on a 10 deg cone at M 3 against the exact first-order cone theory (2 %, about 10 s).
add_test(NAME python_euler_reference_self_test
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/space_marching_euler.py --self-test
                 --hypan $<TARGET_FILE:hypan>)
set_tests_properties(python_euler_reference_self_test PROPERTIES LABELS validation)

# The independent axisymmetric Euler solution of a sphere (python/sphere_euler.py): its coarse
# self-check at M 6 against the pitot formula and Billig's standoff correlation (about 10 s).
add_test(NAME python_sphere_euler_self_test
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/sphere_euler.py --self-test)
set_tests_properties(python_sphere_euler_self_test PROPERTIES LABELS validation)

# The unified model's validation report (docs/validation/unified.md), regenerated into a temp
# dir: every job it reads runs (about 25 s; not under the sanitizers).
add_test(NAME python_unified_validation
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/unified_validation.py
                 --hypan $<TARGET_FILE:hypan> --out ${CMAKE_CURRENT_BINARY_DIR}/unified_validation_smoke)
set_tests_properties(python_unified_validation PROPERTIES LABELS slow
                     PASS_REGULAR_EXPRESSION "wrote .*unified.md")

# The wind-tunnel comparisons (docs/validation/wind_tunnel.md), regenerated into a temp dir on the
# fineness-3 bodies and the sphere-capped cone (--quick; about 2 CPU-minutes; not under the
# sanitizers): every job it writes runs and every measured point is compared.
add_test(NAME python_wind_tunnel_validation
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/wind_tunnel_validation.py --quick
                 --hypan $<TARGET_FILE:hypan> --out ${CMAKE_CURRENT_BINARY_DIR}/wind_tunnel_smoke)
set_tests_properties(python_wind_tunnel_validation PROPERTIES LABELS slow
                     PASS_REGULAR_EXPRESSION "wrote .*wind_tunnel.md")

# The normal force at incidence with the viscous crossflow (docs/validation/crossflow.md), the
# short Arcas model at three Mach numbers (--quick; about 1.5 CPU-minutes; not under the
# sanitizers): every job runs, no case fails and every measured point is compared.
add_test(NAME python_crossflow_validation
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/crossflow_validation.py --quick
                 --hypan $<TARGET_FILE:hypan> --out ${CMAKE_CURRENT_BINARY_DIR}/crossflow_smoke)
set_tests_properties(python_crossflow_validation PROPERTIES LABELS slow
                     PASS_REGULAR_EXPRESSION "wrote .*crossflow.md")

# The Python module, against the command (tests/python/test_python_module.py).
if(HYPAN_BUILD_PYTHON)
  add_test(NAME python_module
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                   ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_python_module.py
                   $<TARGET_FILE:hypan> ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES LABELS python)
endif()
if(HYPAN_BUILD_PYTHON)
  add_test(NAME python_example
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                   ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/cn_alpha_against_mach.py)
  add_test(NAME python_example_analysis
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                   ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/nose_length_study.py)
  set_tests_properties(python_example python_example_analysis PROPERTIES LABELS python)
endif()

# The C++ package: install, find_package(hypan) from a separate project, link hypan::hypan, run
# (not with the sanitizers: the consumer is an ordinary build).
if(NOT HYPAN_SANITIZE)
  add_test(NAME cpp_package
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/package-check -DVERSION=${PROJECT_VERSION}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
  set_tests_properties(cpp_package PROPERTIES LABELS package TIMEOUT 600)
endif()
