# The harness's main job (DESIGN.md, Layers: models, sim, sensors_sim, perception): scenario
# files, the scenes they plan, the runner, grading against the truth, reports and gates.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

ingress_add_layer(scenarios
  SOURCES
    batch.cc
    catalog_config.cc
    gates.cc
    gnuplot.cc
    grading.cc
    metric.cc
    metrics_table.cc
    report.cc
    results_file.cc
    scenario.cc
    scene_capture.cc
    scene_figure.cc
    scene_plan.cc
    scene_run.cc
    tuning.cc
    vehicle_draw.cc
  DEPENDS
    ingress::perception ingress::models ingress::sim ingress::sensors_sim
  PRIVATE_DEPENDS
    yaml-cpp nlohmann_json::nlohmann_json)
