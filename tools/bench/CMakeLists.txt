find_package(benchmark REQUIRED)
find_package(mujoco 2.2 REQUIRED)

# One program for every benchmark: tools/run bench [--benchmark_filter=REGEX].
add_executable(ingress_bench bench_main.cc heightmap_bench.cc mesh_sensors_bench.cc parts_bench.cc
                             perception_bench.cc registration_bench.cc sensors_bench.cc
                             modern_sensors_bench.cc view_set_bench.cc)
target_link_libraries(ingress_bench PRIVATE ingress::perception ingress::scenarios ingress::sensors_sim
                                            mujoco::mujoco benchmark::benchmark)
ingress_set_compile_options(ingress_bench)
# The view set's scenes are captured once into the build tree and read back after.
target_compile_definitions(ingress_bench PRIVATE INGRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 INGRESS_BENCH_VIEW_SET="${CMAKE_BINARY_DIR}/bench_view_set")
