find_package(benchmark REQUIRED)
find_package(mujoco 2.2 REQUIRED)

# One program for every benchmark: tools/run bench [--benchmark_filter=REGEX].
add_executable(ingress_bench bench_main.cc heightmap_bench.cc mesh_sensors_bench.cc parts_bench.cc
                             perception_bench.cc registration_bench.cc sensors_bench.cc
                             modern_sensors_bench.cc)
target_link_libraries(ingress_bench PRIVATE ingress::perception ingress::sensors_sim
                                            mujoco::mujoco benchmark::benchmark)
ingress_set_compile_options(ingress_bench)
