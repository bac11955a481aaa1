# A robot's project that links only the perception library.
cmake_minimum_required(VERSION 3.25)
project(ingress_consumer LANGUAGES C CXX)  # C: PCL pulls in VTK, whose MPI target needs it
find_package(ingress REQUIRED COMPONENTS perception)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE ingress::perception)
