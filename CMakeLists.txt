cmake_minimum_required(VERSION 3.16)
project(Intrinsic_simplification VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

option(INTRINSIC_SIMPLIFICATION_BUILD_TESTS "Build the tests" ON)
option(INTRINSIC_SIMPLIFICATION_BUILD_PROGRAMS "Build the tools, examples and benchmarks" ON)
option(INTRINSIC_SIMPLIFICATION_USE_TBB "Use TBB for Parallel_tag when it is found" ON)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Boost 1.66 REQUIRED)
if(INTRINSIC_SIMPLIFICATION_USE_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
endif()

# The package: header only.
add_library(Intrinsic_simplification INTERFACE)
add_library(CGAL::Intrinsic_simplification ALIAS Intrinsic_simplification)
target_include_directories(Intrinsic_simplification INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Intrinsic_simplification INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(Intrinsic_simplification INTERFACE cxx_std_17)

# Warnings for everything built here (not propagated to users).
add_library(intrinsic_simplification_warnings INTERFACE)
target_compile_options(intrinsic_simplification_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-unused-parameter -Wno-deprecated-declarations>)

# Sanitizers for everything built here (not propagated to users: the installed package carries no
# such flag): a comma-separated list for -fsanitize=, e.g.
#   -DINTRINSIC_SIMPLIFICATION_SANITIZE=address,undefined
# (scripts/test.sh runs the whole suite so in BUILD_DIR-sanitize/). Every finding is fatal
# (-fno-sanitize-recover=all: a UBSan report fails the test as an ASan one does). -O1 -g1 come
# after the build type's flags, so they win over its -O level: a short run with stacks that name
# every frame, inlined ones included, with file and line (-g1 is line tables and function names;
# full -g would add a sixth to the compile time for local variables only a debugger reads).
# NDEBUG follows the build type. The benchmarks, which ctest does not run, are left out of `all`
# (a quarter of the sanitized compile time); `--target benchmark_...` builds one.
set(INTRINSIC_SIMPLIFICATION_SANITIZE "" CACHE STRING
    "Sanitizers for the programs built here, as for -fsanitize= (e.g. address,undefined); empty: none")
add_library(intrinsic_simplification_sanitize INTERFACE)
if(INTRINSIC_SIMPLIFICATION_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "INTRINSIC_SIMPLIFICATION_SANITIZE needs GCC or Clang")
  endif()
  if(NOT INTRINSIC_SIMPLIFICATION_SANITIZE MATCHES "^[a-z-]+(,[a-z-]+)*$")
    message(FATAL_ERROR "INTRINSIC_SIMPLIFICATION_SANITIZE: a comma-separated list of sanitizers, "
                        "e.g. address,undefined; got '${INTRINSIC_SIMPLIFICATION_SANITIZE}'")
  endif()
  set(_sanitize_flags -fsanitize=${INTRINSIC_SIMPLIFICATION_SANITIZE} -fno-sanitize-recover=all)
  # UBSan's alignment, null and object-size checks cost 40 % of the sanitized compile time (71 s
  # against 44 s on geodesic_distances.cpp) for errors that ASan reports too (null dereferences,
  # out-of-bounds accesses) or that x86 does not fault on (alignment): left out, to keep CI short.
  if(INTRINSIC_SIMPLIFICATION_SANITIZE MATCHES "undefined")
    list(APPEND _sanitize_flags -fno-sanitize=alignment,null,object-size)
  endif()
  target_compile_options(intrinsic_simplification_sanitize INTERFACE
    ${_sanitize_flags} -fno-omit-frame-pointer -O1 -g1)
  target_link_options(intrinsic_simplification_sanitize INTERFACE ${_sanitize_flags})
  message(STATUS "Sanitizers: ${INTRINSIC_SIMPLIFICATION_SANITIZE} (-O1 -g1; benchmarks not in all)")
endif()

# Programs link the package, TBB when present, the warnings and the sanitizers; they find CGAL's
# data set through INTRINSIC_SIMPLIFICATION_DATA.
function(intrinsic_simplification_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Intrinsic_simplification intrinsic_simplification_warnings
                                        intrinsic_simplification_sanitize)
  target_compile_definitions(${name} PRIVATE INTRINSIC_SIMPLIFICATION_DATA="${INTRINSIC_SIMPLIFICATION_DATA}")
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${name} PRIVATE CGAL::TBB_support)
  endif()
  if(INTRINSIC_SIMPLIFICATION_SANITIZE AND name MATCHES "^benchmark_")
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endfunction()

# CGAL's data set (Debian: libcgal-demo ships it as a tarball). The few files used are extracted
# into the build tree at configure time.
set(INTRINSIC_SIMPLIFICATION_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
    CACHE FILEPATH "CGAL's data set tarball (Debian package libcgal-demo)")
set(INTRINSIC_SIMPLIFICATION_DATA_DIR "${CMAKE_CURRENT_BINARY_DIR}/cgal_data")
if(EXISTS "${INTRINSIC_SIMPLIFICATION_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${INTRINSIC_SIMPLIFICATION_DATA_DIR}/data/points_3/b9_training.ply")
  file(ARCHIVE_EXTRACT INPUT "${INTRINSIC_SIMPLIFICATION_CGAL_DATA_ARCHIVE}"
       DESTINATION "${INTRINSIC_SIMPLIFICATION_DATA_DIR}"
       PATTERNS data/points_3/kitten.xyz data/points_3/building.ply data/points_3/radar.xyz
                data/points_3/ball.ply data/points_3/b9_training.ply data/points_3/spheres.ply
                data/meshes/armadillo.off data/meshes/bunny00.off)
endif()
set(INTRINSIC_SIMPLIFICATION_DATA "${INTRINSIC_SIMPLIFICATION_DATA_DIR}/data")

if(INTRINSIC_SIMPLIFICATION_BUILD_PROGRAMS)
  add_subdirectory(src)
  add_subdirectory(benchmark)
  add_subdirectory(examples)
endif()
if(INTRINSIC_SIMPLIFICATION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# The HTML manual, when doxygen is found: `cmake --build build --target doc` runs it on
# doc/Intrinsic_simplification/Doxyfile from the source root, into build/doc/html; any warning fails
# the target (WARN_AS_ERROR in the Doxyfile). Not in `all`; scripts/test.sh builds it, so CI does.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(_doxyfile "${CMAKE_CURRENT_BINARY_DIR}/doc/Doxyfile")
  file(WRITE "${_doxyfile}" "@INCLUDE = ${CMAKE_CURRENT_SOURCE_DIR}/doc/Intrinsic_simplification/Doxyfile\n"
                            "OUTPUT_DIRECTORY = ${CMAKE_CURRENT_BINARY_DIR}/doc\n")
  add_custom_target(doc COMMAND "${DOXYGEN_EXECUTABLE}" "${_doxyfile}"
                    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                    COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/doc/html/index.html" VERBATIM)
endif()

# Installation: headers and a CMake package config, so that
#   find_package(Intrinsic_simplification) + target_link_libraries(app CGAL::Intrinsic_simplification)
# works after `cmake --install`.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Intrinsic_simplification EXPORT Intrinsic_simplificationTargets)
install(EXPORT Intrinsic_simplificationTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_simplification)
configure_package_config_file(cmake/Intrinsic_simplificationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_simplificationConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_simplification)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_simplificationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_simplificationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Intrinsic_simplificationConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_simplification)
