# hypan::kernels — pure numerics: no I/O, no Embree/HDF5/OpenMP in its headers.
add_library(hypan_kernels STATIC
  src/cubic_interpolation.cpp
  src/supersonic_influence.cpp
  src/harmonic_influence.cpp
  src/supersonic_influence_batch.cpp
  src/superinclined_influence.cpp
  src/plate_spline.cpp
)
# libmvec vector atan2/log1p for the batched kernel (GCC 12 calls them only with these flags and simd
# declarations; checked with nm for the _ZGV symbols): no errno, no traps,
# IEEE otherwise (no -ffast-math).
set_source_files_properties(src/supersonic_influence_batch.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fopenmp-simd")
add_library(hypan::kernels ALIAS hypan_kernels)
target_include_directories(hypan_kernels PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(hypan_kernels PROPERTIES EXPORT_NAME kernels)
target_link_libraries(hypan_kernels PRIVATE hypan::options Eigen3::Eigen)
