# The benchmarks: not tests (ctest does not run them); build them in Release. They share
# measure.h (timing, peak memory, inputs from CGAL's data set).
intrinsic_simplification_program(benchmark_geodesic_engine benchmark_geodesic_engine.cpp)
intrinsic_simplification_program(benchmark_simplification benchmark_simplification.cpp)
intrinsic_simplification_program(benchmark_resampling benchmark_resampling.cpp)
# It compares Parallel_tag runs: only with TBB (else it would stop `all` at its #error).
if(TARGET CGAL::TBB_support)
  intrinsic_simplification_program(benchmark_neighborhoods benchmark_neighborhoods.cpp)
endif()
