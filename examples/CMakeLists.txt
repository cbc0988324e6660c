# The examples: each a short program on CGAL's data set, run by ctest (test/CMakeLists.txt).
# The sanitized build (INTRINSIC_SIMPLIFICATION_SANITIZE, scripts/test.sh) leaves them out of
# `all` and ctest, as it does the benchmarks: their code paths run sanitized in the tests, and
# sanitized compiles cost about 3 times as much.
set(INTRINSIC_SIMPLIFICATION_EXAMPLES
    geodesic_distances simplify_point_set simplify_vector simplify_with_normals_and_colors
    progress_and_cancellation density_bound radii_and_cells level_of_detail resample_point_set
    weighted_simplification custom_domain)
# They run on small inputs, so they are compiled at -O1 (after the build type's -O3, so it wins):
# a third less compile time each (46.5 s against 30.5 s of CPU for one), which is most of what
# CI pays for them.
foreach(_example IN LISTS INTRINSIC_SIMPLIFICATION_EXAMPLES)
  intrinsic_simplification_program(${_example} ${_example}.cpp)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${_example} PRIVATE -O1)
  endif()
  if(INTRINSIC_SIMPLIFICATION_SANITIZE)
    set_target_properties(${_example} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endforeach()
