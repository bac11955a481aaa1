find_package(benchmark REQUIRED)

add_executable(ingress_bench heightmap_bench.cc)
target_link_libraries(ingress_bench PRIVATE ingress::perception benchmark::benchmark_main)
ingress_set_compile_options(ingress_bench)
