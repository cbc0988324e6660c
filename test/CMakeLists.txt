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
intrinsic_simplification_test(test_bad_input)
intrinsic_simplification_test(test_enhanced_neighborhoods)
intrinsic_simplification_test(test_resample)
intrinsic_simplification_test(test_weights)
intrinsic_simplification_test(test_curvature)
intrinsic_simplification_test(test_local_density)
intrinsic_simplification_test(test_levels_of_detail)
intrinsic_simplification_test(test_las)

# CGAL's LAS files, for test_las: the data set has none, its examples and demo tarballs three
# (Debian: libcgal-demo), extracted here at configure time.
set(_las_data "${CMAKE_CURRENT_BINARY_DIR}/cgal_las")
set(_las_files examples/Point_set_processing_3/data/urban.las examples/Point_set_processing_3/data/pig_points.las
               demo/Polyhedron/testing/data/oni.las)
get_filename_component(_cgal_doc "${INTRINSIC_SIMPLIFICATION_CGAL_DATA_ARCHIVE}" DIRECTORY)
foreach(_las IN LISTS _las_files)
  string(REGEX MATCH "^[a-z]+" _tarball "${_las}")
  if(EXISTS "${_cgal_doc}/${_tarball}.tar.gz" AND NOT EXISTS "${_las_data}/${_las}")
    file(ARCHIVE_EXTRACT INPUT "${_cgal_doc}/${_tarball}.tar.gz" DESTINATION "${_las_data}" PATTERNS "${_las}")
  endif()
endforeach()
set(_las_found ON)
foreach(_las IN LISTS _las_files)
  if(NOT EXISTS "${_las_data}/${_las}")
    set(_las_found OFF)
  endif()
endforeach()
if(_las_found)
  target_compile_definitions(test_las PRIVATE INTRINSIC_SIMPLIFICATION_LAS_DATA="${_las_data}")
else()
  message(STATUS "test_las: CGAL's examples or demo tarball not found next to ${INTRINSIC_SIMPLIFICATION_CGAL_DATA_ARCHIVE}; "
                 "their LAS files are not read")
endif()

# The installed package works from a user's project (find_package + target_link_libraries).
add_test(NAME install_and_use_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)

# The command-line tool: option validation (exit 2 with a message naming the option), runtime
# errors (exit 1) and one good run on CGAL's kitten.
if(TARGET intrinsic_simplify)
  set(_tool_dir "${CMAKE_CURRENT_BINARY_DIR}/tool")
  file(MAKE_DIRECTORY "${_tool_dir}")
  set(_kitten "${INTRINSIC_SIMPLIFICATION_DATA}/points_3/kitten.xyz")
  set(_out "${_tool_dir}/out.xyz")
  # intrinsic_simplify_tool(<name> <exit code> <regex> <arguments, '|'-separated> [EXTRA -D...])
  function(intrinsic_simplify_tool name rc regex args)
    add_test(NAME tool_${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:intrinsic_simplify> "-DARGS=${args}"
                     -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tool/run_tool.cmake)
  endfunction()
  set(_size_msg "--size: must be an integer from 1 to 2\\^53")
  intrinsic_simplify_tool(size_zero 2 "${_size_msg}.*got '0'" "${_kitten}|-o|${_out}|--size|0")
  intrinsic_simplify_tool(size_negative 2 "${_size_msg}.*got '-5'" "${_kitten}|-o|${_out}|--size|-5")
  intrinsic_simplify_tool(size_fraction 2 "${_size_msg}.*got '1.5'" "${_kitten}|-o|${_out}|--size|1.5")
  intrinsic_simplify_tool(size_too_large 2 "${_size_msg}.*got '1e20'" "${_kitten}|-o|${_out}|--size|1e20")
  intrinsic_simplify_tool(size_above_2_53 2 "${_size_msg}" "${_kitten}|-o|${_out}|--size|9007199254740993")
  intrinsic_simplify_tool(size_text 2 "${_size_msg}.*got 'ten'" "${_kitten}|-o|${_out}|--size|ten")
  set(_percent_msg "--percent: must be a number greater than 0 and at most 100")
  intrinsic_simplify_tool(percent_zero 2 "${_percent_msg}.*got '0'" "${_kitten}|-o|${_out}|--percent|0")
  intrinsic_simplify_tool(percent_above_100 2 "${_percent_msg}.*got '101'" "${_kitten}|-o|${_out}|--percent|101")
  set(_rho_msg "--rho: must be a finite number greater than 0")
  intrinsic_simplify_tool(rho_zero 2 "${_rho_msg}.*got '0'" "${_kitten}|-o|${_out}|--rho|0")
  intrinsic_simplify_tool(rho_negative 2 "${_rho_msg}.*got '-1'" "${_kitten}|-o|${_out}|--rho|-1")
  intrinsic_simplify_tool(rho_nan 2 "${_rho_msg}.*got 'nan'" "${_kitten}|-o|${_out}|--rho|nan")
  intrinsic_simplify_tool(rho_inf 2 "${_rho_msg}.*got 'inf'" "${_kitten}|-o|${_out}|--rho|inf")
  set(_seed_msg "--seed: must be an integer from 0 to 2\\^32 - 1")
  intrinsic_simplify_tool(seed_too_large 2 "${_seed_msg}.*got '4294967296'" "${_kitten}|-o|${_out}|--seed|4294967296")
  intrinsic_simplify_tool(seed_fraction 2 "${_seed_msg}.*got '1.5'" "${_kitten}|-o|${_out}|--seed|1.5")
  intrinsic_simplify_tool(seed_negative 2 "${_seed_msg}.*got '-1'" "${_kitten}|-o|${_out}|--seed|-1")
  intrinsic_simplify_tool(size_and_percent 2 "--size excludes --percent"
                          "${_kitten}|-o|${_out}|--size|10|--percent|5")
  intrinsic_simplify_tool(two_inputs 2 "INPUT: at most one input file, got 2"
                          "${_kitten}|${_kitten}|-o|${_out}")
  intrinsic_simplify_tool(missing_output 2 "-o is required" "${_kitten}|--size|10")
  intrinsic_simplify_tool(unknown_option 2 "--frobnicate" "${_kitten}|-o|${_out}|--frobnicate")
  intrinsic_simplify_tool(unwritable_report 1 "cannot open report file '/nonexistent/dir/r.json'"
                          "${_kitten}|-o|${_out}|--size|10|--report|/nonexistent/dir/r.json")
  intrinsic_simplify_tool(unwritable_output 1 "cannot open output file '/nonexistent/dir/o.xyz'"
                          "${_kitten}|-o|/nonexistent/dir/o.xyz|--size|10")
  intrinsic_simplify_tool(kitten_size 0 "\"kept\":100,"
                          "${_kitten}|-o|${_tool_dir}/kitten_100.xyz|--size|100|--seed|7|--report|${_tool_dir}/kitten_100.json"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_100.xyz|${_tool_dir}/kitten_100.json")
  # Under ctest stderr is no terminal: no progress bar; --quiet prints nothing at all.
  intrinsic_simplify_tool(no_progress_bar_off_a_terminal 0 "\"kept\":100,"
                          "${_kitten}|-o|${_tool_dir}/kitten_bar.xyz|--size|100"
                          "-DEXPECT_NO_REGEX=\\[#|%"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_bar.xyz")
  intrinsic_simplify_tool(quiet 0 "^$"
                          "${_kitten}|-o|${_tool_dir}/kitten_quiet.ply|--size|100|--quiet|--report|${_tool_dir}/kitten_quiet.json"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_quiet.ply|${_tool_dir}/kitten_quiet.json")
  intrinsic_simplify_tool(kitten_percent_rho 0 "\"kept\":[0-9]+,"
                          "${_kitten}|-o|${_tool_dir}/kitten_rho.ply|--percent|5|--rho|0.05"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_rho.ply")

  # LAS (src/las_file.h): a non-LAS input written as LAS, a LAZ output refused before the
  # computation, LAS in --help, and CGAL's urban scan simplified as LAS (test/bad_input/bad_input.py
  # checks the fields and header of LAS outputs, test_las the reader and writer).
  intrinsic_simplify_tool(las_from_xyz 0 "\"kept\":100,"
                          "${_kitten}|-o|${_tool_dir}/kitten_100.las|--size|100"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_100.las")
  intrinsic_simplify_tool(las_output_laz 1 "^[^{]*output '.*out\\.laz': LAZ \\(compressed LAS\\) is not supported"
                          "${_kitten}|-o|${_tool_dir}/out.laz|--size|100")
  intrinsic_simplify_tool(help_las 0 "LAS \\(1.2 to 1.4, point data formats 0 to 10, uncompressed; LAZ is refused\\).*scale of 0.001"
                          "--help")
  if(_las_found)
    intrinsic_simplify_tool(las_urban 0 "\"kept\":1000,.*urban.las, 13511 points"
                            "${_las_data}/examples/Point_set_processing_3/data/urban.las|-o|${_tool_dir}/urban_1000.las|--size|1000"
                            "-DEXPECT_FILE=${_tool_dir}/urban_1000.las")
  endif()

  # --help: every option, examples, the exit codes.
  intrinsic_simplify_tool(help 0
                          "--size N.*--percent P.*--levels P1,P2.*--rho R.*--seed S.*--weights PROPERTY.*--curvature S.*Examples:.*--levels 0.25,1,5.*--weights.*--curvature 3.*Exit codes:.*0 .*1 .*2 .*3 "
                          "--help")
  # Options without their value, repeated or combined wrongly: the option and its range named.
  intrinsic_simplify_tool(size_missing_value 2 "--size: .*missing.*--size takes N, an integer from 1 to 2\\^53"
                          "${_kitten}|-o|${_out}|--size")
  intrinsic_simplify_tool(levels_twice 2 "--levels: .*received 2.*percentages greater than 0 and at most 100"
                          "${_kitten}|-o|${_out}|--levels|1|--levels|2")
  set(_levels_msg "--levels: each level must be a percentage greater than 0 and at most 100")
  intrinsic_simplify_tool(levels_zero 2 "${_levels_msg}, got '0' in '0,5'" "${_kitten}|-o|${_out}|--levels|0,5")
  intrinsic_simplify_tool(levels_above_100 2 "${_levels_msg}, got '101'" "${_kitten}|-o|${_out}|--levels|5,101")
  intrinsic_simplify_tool(levels_empty_item 2 "${_levels_msg}, got '' in '1,,5'" "${_kitten}|-o|${_out}|--levels|1,,5")
  intrinsic_simplify_tool(levels_text 2 "${_levels_msg}, got 'all'" "${_kitten}|-o|${_out}|--levels|all")
  intrinsic_simplify_tool(levels_twice_the_same 2 "--levels: two levels of 1 % in '1,5,1.0'"
                          "${_kitten}|-o|${_out}|--levels|1,5,1.0")
  intrinsic_simplify_tool(levels_and_size 2 "--size excludes --levels" "${_kitten}|-o|${_out}|--levels|1|--size|10")
  intrinsic_simplify_tool(levels_and_rho 2 "--levels excludes --rho" "${_kitten}|-o|${_out}|--levels|1|--rho|0.1")
  intrinsic_simplify_tool(levels_and_resample 2 "--levels: not with --resample"
                          "${_kitten}|-o|${_out}|--levels|1|--resample")
  intrinsic_simplify_tool(weights_xyz_input 2 "--weights: needs a PLY input"
                          "${_kitten}|-o|${_out}|--weights|w")
  set(_curvature_msg "--curvature: must be a number from 0 to 100")
  intrinsic_simplify_tool(curvature_negative 2 "${_curvature_msg}.*got '-1'" "${_kitten}|-o|${_out}|--curvature|-1")
  intrinsic_simplify_tool(curvature_above_100 2 "${_curvature_msg}.*got '101'" "${_kitten}|-o|${_out}|--curvature|101")
  intrinsic_simplify_tool(curvature_nan 2 "${_curvature_msg}.*got 'nan'" "${_kitten}|-o|${_out}|--curvature|nan")
  # --curvature: written, unchecked (the report's density null), exit code 0; 0 is the uniform run, checked.
  intrinsic_simplify_tool(curvature_kitten 0 "\"curvature\":3\\.0.*\"density\":null.*--curvature: no density check"
                          "${_kitten}|-o|${_tool_dir}/kitten_curved.ply|--size|200|--curvature|3"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_curved.ply")
  intrinsic_simplify_tool(curvature_zero_is_uniform 0 "\"curvature\":0\\.0.*\"density\":\\{"
                          "${_kitten}|-o|${_tool_dir}/kitten_flat.ply|--size|200|--curvature|0"
                          "-DEXPECT_FILE=${_tool_dir}/kitten_flat.ply")
  # --levels: each level file a prefix of the next, each checked for its own radius (test/tool/check_levels.cmake).
  # The kitten's 5210 points: 0.5, 1, 5 and 10 % are 26, 52, 261 (260.5 rounded up) and 521.
  function(intrinsic_simplify_levels name)
    add_test(NAME tool_${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:intrinsic_simplify> ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tool/check_levels.cmake)
  endfunction()
  intrinsic_simplify_levels(levels_kitten
      "-DARGS=${_kitten}|-o|${_tool_dir}/kitten_lod.ply|--levels|5,0.5,10,1|--report|${_tool_dir}/kitten_lod.json"
      "-DOUTPUT=${_tool_dir}/kitten_lod.ply" "-DREPORT=${_tool_dir}/kitten_lod.json"
      "-DPERCENTS=0.5,1,5,10" "-DSIZES=26,52,261,521")
  # Under --weights: the same nesting, nothing checked, exit code 0.
  intrinsic_simplify_levels(levels_weights
      "-DWEIGHTED_FROM=${_kitten}" "-DWEIGHTED_PLY=${_tool_dir}/kitten_w.ply"
      "-DARGS=${_tool_dir}/kitten_w.ply|-o|${_tool_dir}/kitten_w_lod.ply|--levels|1,5|--weights|w|--report|${_tool_dir}/kitten_w_lod.json"
      "-DOUTPUT=${_tool_dir}/kitten_w_lod.ply" "-DREPORT=${_tool_dir}/kitten_w_lod.json"
      "-DPERCENTS=1,5" "-DSIZES=52,261" "-DEXPECT_OK=null" "-DEXPECT_REGEX=--weights: no density check")
  # The building's 100 points fail their check (a known limit, README): exit code 3, the levels written.
  intrinsic_simplify_levels(levels_fail_exit_3
      "-DARGS=${INTRINSIC_SIMPLIFICATION_DATA}/points_3/building.ply|-o|${_tool_dir}/building_lod.ply|--levels|0.1,0.2|--report|${_tool_dir}/building_lod.json"
      "-DOUTPUT=${_tool_dir}/building_lod.ply" "-DREPORT=${_tool_dir}/building_lod.json"
      "-DPERCENTS=0.1,0.2" "-DSIZES=100,200" "-DEXPECT_RC=3" "-DEXPECT_OK=mixed"
      "-DEXPECT_REGEX=density check failed: level 0.1 % \\(100 points")

  # Bad and edge input files (issue 14): test/bad_input/bad_input.py makes each case's files in
  # the build tree, runs the tool and checks the exit code, the message, the output's point count
  # and that the input is unchanged; one ctest test per case.
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(_bad_input "${CMAKE_CURRENT_SOURCE_DIR}/bad_input/bad_input.py")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_bad_input}")
  execute_process(COMMAND ${Python3_EXECUTABLE} "${_bad_input}" list
                  OUTPUT_VARIABLE _bad_input_cases RESULT_VARIABLE _bad_input_rc)
  if(NOT _bad_input_rc EQUAL 0)
    message(FATAL_ERROR "bad_input.py list failed (${_bad_input_rc})")
  endif()
  string(REGEX REPLACE "\n$" "" _bad_input_cases "${_bad_input_cases}")
  string(REPLACE "\n" ";" _bad_input_cases "${_bad_input_cases}")
  foreach(_case IN LISTS _bad_input_cases)
    add_test(NAME bad_input_${_case}
             COMMAND ${Python3_EXECUTABLE} "${_bad_input}" --tool $<TARGET_FILE:intrinsic_simplify>
                     --work "${CMAKE_CURRENT_BINARY_DIR}/bad_input" --data "${INTRINSIC_SIMPLIFICATION_DATA}"
                     run ${_case})
  endforeach()
endif()

# The examples, each on its default input (CGAL's data set); each exits with 0 only when what it
# shows worked (it checks its own result). Not in the sanitized build (examples/CMakeLists.txt).
if(INTRINSIC_SIMPLIFICATION_BUILD_PROGRAMS AND NOT INTRINSIC_SIMPLIFICATION_SANITIZE)
  add_test(NAME example_geodesic_distances
           COMMAND geodesic_distances ${INTRINSIC_SIMPLIFICATION_DATA}/points_3/kitten.xyz)
  foreach(_example IN ITEMS simplify_point_set simplify_vector simplify_with_normals_and_colors
                            progress_and_cancellation density_bound radii_and_cells level_of_detail
                            resample_point_set weighted_simplification custom_domain)
    add_test(NAME example_${_example} COMMAND ${_example})
  endforeach()
endif()
