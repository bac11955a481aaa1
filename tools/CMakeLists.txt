find_package(CLI11 2.1 REQUIRED)

# The commands as a library, so the executable and the benchmarks stay thin.
add_library(ingress_cli STATIC
  command_capture.cc
  command_cloud.cc
  command_config.cc
  command_heightmap.cc
  command_model.cc
  command_perceive.cc
  command_run.cc
  command_submit.cc
  parts_output.cc
  perceive_view.cc
  command_vehicles.cc
  config_options.cc
  progress_bar.cc
  slurm_scripts.cc
  submit_resources.cc
  vehicle_figure.cc)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(ingress_cli PUBLIC ingress::perception ingress::models ingress::sensors_sim
                                         ingress::scenarios
                                         CLI11::CLI11 nlohmann_json::nlohmann_json)
ingress_set_compile_options(ingress_cli)
ingress_set_unity_build(ingress_cli)

add_executable(ingress ingress_main.cc)
target_link_libraries(ingress PRIVATE ingress_cli)
target_compile_definitions(ingress PRIVATE INGRESS_VERSION="${PROJECT_VERSION}")
ingress_set_compile_options(ingress)

add_subdirectory(bench)
