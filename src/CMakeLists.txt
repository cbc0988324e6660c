# intrinsic_simplify parses its options with CLI11 and writes its report with nlohmann-json (both
# header only; Debian: libcli11-dev, nlohmann-json3-dev).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)

intrinsic_simplification_program(intrinsic_simplify intrinsic_simplify.cpp)
target_link_libraries(intrinsic_simplify PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
intrinsic_simplification_program(intrinsic_geodesics intrinsic_geodesics.cpp)
