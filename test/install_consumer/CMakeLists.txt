# A user's project: finds the installed package and builds against it.
cmake_minimum_required(VERSION 3.16)
project(install_consumer LANGUAGES CXX)
find_package(Intrinsic_simplification REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Intrinsic_simplification)
