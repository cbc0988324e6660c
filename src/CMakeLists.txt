# intrinsic_simplify parses its options with CLI11 (header only; Debian: libcli11-dev).
find_package(CLI11 CONFIG REQUIRED)

intrinsic_simplification_program(intrinsic_simplify intrinsic_simplify.cpp)
target_link_libraries(intrinsic_simplify PRIVATE CLI11::CLI11)
intrinsic_simplification_program(intrinsic_geodesics intrinsic_geodesics.cpp)
