# Boost.Test in its header-only form: each test file is a self-contained program run by ctest.
function(intrinsic_simplification_test name)
  intrinsic_simplification_program(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite --report_level=short)
endfunction()

intrinsic_simplification_test(test_offset_band)
intrinsic_simplification_test(test_fast_marching)
intrinsic_simplification_test(test_farthest_point_sampler)
intrinsic_simplification_test(test_simplify)
intrinsic_simplification_test(test_density_checker)

# The installed package works from a user's project (find_package + target_link_libraries).
add_test(NAME install_and_use_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
