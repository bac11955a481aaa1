find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the tests (temporary folders, random clouds); header-only.
add_library(ingress_test_support INTERFACE)
target_include_directories(ingress_test_support INTERFACE ${PROJECT_SOURCE_DIR})
# The test programs' main: GoogleTest's, with the allocator set as the ingress command sets it.
add_library(ingress_test_main STATIC support/test_main.cc)
target_link_libraries(ingress_test_main PUBLIC GTest::gtest ingress::core ingress_test_support)
ingress_set_compile_options(ingress_test_main)

# Every test program of one label, so a build can make only those: the sanitizer pass of
# `tools/run test` builds ingress_unit_tests alone.
foreach(label unit sim accuracy work)
  add_custom_target(ingress_${label}_tests)
endforeach()

# ingress_add_test(STEM FOLDER LABEL DEPENDS ...): tests/FOLDER/STEM_test.cc as one GoogleTest
# program whose tests CTest lists one by one, labelled unit, sim, accuracy or work (counted
# under valgrind, so never in the sanitizer pass).
# COST (seconds, about) puts a long program's tests first when CTest has no timings of its own yet
# (a fresh clone): started last, the longest ran alone at the end of the first pass.
function(ingress_add_test stem folder label)
  cmake_parse_arguments(ARG "" "COST" "DEPENDS;DEFINITIONS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  set(target ${folder}_${stem}_test)
  add_executable(${target} ${folder}/${stem}_test.cc)
  target_link_libraries(${target} PRIVATE ${ARG_DEPENDS} ingress_test_main)
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  ingress_set_compile_options(${target})
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${label} COST ${ARG_COST}
                       TEST_PREFIX ${folder}/)
  add_dependencies(ingress_${label}_tests ${target})
endfunction()

foreach(stem allocator atomic_file grid_cell)
  ingress_add_test(${stem} core unit DEPENDS ingress::core)
endforeach()

ingress_add_test(point_index spatial unit DEPENDS ingress::spatial pcl_features)

foreach(stem best_window cloud_io config correlative_search floor ground heightmap heightmap_png horizontal_plane
             part_visibility pcd_header pedals steering_wheel stray_points summed_area_table torus_fit
             vehicle_parts vehicle_rectangle view_registration)
  ingress_add_test(${stem} perception unit DEPENDS ingress::perception)
endforeach()

find_package(mujoco 2.2 REQUIRED)
foreach(stem spec_jitter triangle_mesh urdf vehicle_features vehicle_geometry vehicle_import
             vehicle_labels
             vehicle_spec vehicle_truth vehicle_views)
  ingress_add_test(${stem} models unit DEPENDS ingress::models)
endforeach()
ingress_add_test(catalog models unit DEPENDS ingress::models ingress::perception)
# Compiles the MJCF in MuJoCo and casts rays into it.
ingress_add_test(mjcf models sim DEPENDS ingress::models mujoco::mujoco)

ingress_add_test(clutter sim sim DEPENDS ingress::sim)
ingress_add_test(depth_renderer sim sim DEPENDS ingress::sim)
ingress_add_test(mesh_ray_caster sim sim DEPENDS ingress::sim mujoco::mujoco)
ingress_add_test(xtion sensors_sim sim DEPENDS ingress::sensors_sim)
ingress_add_test(hokuyo sensors_sim sim DEPENDS ingress::sensors_sim)
ingress_add_test(realsense sensors_sim sim DEPENDS ingress::sensors_sim)
ingress_add_test(mid360 sensors_sim sim DEPENDS ingress::sensors_sim ingress::perception)
ingress_add_test(sensor_poses sensors_sim sim DEPENDS ingress::sensors_sim)
ingress_add_test(pose_graph sensors_sim unit DEPENDS ingress::sensors_sim)
ingress_add_test(heads sensors_sim unit DEPENDS ingress::sensors_sim)
ingress_add_test(tsdf_volume sensors_sim unit DEPENDS ingress::sensors_sim)
ingress_add_test(depth_camera sensors_sim unit DEPENDS ingress::sensors_sim)
ingress_add_test(walkaround sensors_sim sim COST 25 DEPENDS ingress::sensors_sim)
ingress_add_test(frame_alignment sensors_sim sim DEPENDS ingress::sensors_sim)
# The settings tree, and a scenario's simulation: section reaching the sensors.
ingress_add_test(simulation_settings sensors_sim sim DEPENDS ingress::scenarios)

foreach(stem gates grading metrics_table results_file scene_plan tuning)
  ingress_add_test(${stem} scenarios unit DEPENDS ingress::scenarios)
endforeach()
foreach(stem scenario vehicle_draw)
  ingress_add_test(${stem} scenarios unit DEPENDS ingress::scenarios
                   DEFINITIONS INGRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
ingress_add_test(batch scenarios sim COST 35 DEPENDS ingress::scenarios)
ingress_add_test(modern_sensors scenarios sim DEPENDS ingress::scenarios)
# An imported mesh vehicle through a whole scene beside the parametric one.
ingress_add_test(mesh_vehicle scenarios accuracy COST 60 DEPENDS ingress::scenarios)

# Accuracy gates: perception on simulated scenes graded against their truth.
# One walkaround per vehicle grades the rectangle, the registration of twelve views and the parts.
ingress_add_test(walkaround_accuracy perception accuracy COST 30 DEPENDS ingress_cli)

ingress_add_test(ingress_cli tools unit DEPENDS ingress::perception ingress::models
                 DEFINITIONS INGRESS_BINARY="$<TARGET_FILE:ingress>")
add_dependencies(tools_ingress_cli_test ingress)
ingress_add_test(progress_bar tools unit DEPENDS ingress_cli)
ingress_add_test(ingress_run tools sim COST 30 DEPENDS ingress::scenarios
                 DEFINITIONS INGRESS_BINARY="$<TARGET_FILE:ingress>")
add_dependencies(tools_ingress_run_test ingress)
ingress_add_test(slurm_scripts tools unit DEPENDS ingress_cli)
# A single-node Slurm on loopback (Debian's slurm-wlm and munge), started and stopped by the test.
ingress_add_test(slurm_submit tools sim COST 60 DEPENDS ingress::scenarios
                 DEFINITIONS INGRESS_BINARY="$<TARGET_FILE:ingress>")
add_dependencies(tools_slurm_submit_test ingress)

# Robustness: broken files for every reader, through the library and the command.
ingress_add_test(bad_files robustness unit DEPENDS ingress::scenarios ingress_cli
                 DEFINITIONS INGRESS_BINARY="$<TARGET_FILE:ingress>")
add_dependencies(robustness_bad_files_test ingress)
ingress_add_test(bad_clouds robustness unit DEPENDS ingress::perception)

# The perception's work grows at most linearly with the cloud: instructions counted by callgrind
# in a probe program.
add_executable(robustness_work_probe robustness/work_probe.cc)
target_link_libraries(robustness_work_probe PRIVATE ingress::perception ingress_test_support)
ingress_set_compile_options(robustness_work_probe)
ingress_add_test(linear_work robustness work COST 30
                 DEFINITIONS INGRESS_WORK_PROBE="$<TARGET_FILE:robustness_work_probe>")
add_dependencies(robustness_linear_work_test robustness_work_probe)

# Fuzz targets: tests/robustness/fuzz/NAME_fuzz.cc. Each one's corpus is replayed as a unit test
# in every build; with INGRESS_BUILD_FUZZERS (the fuzz preset: clang) each is also a libFuzzer
# program, which `tools/run fuzz` runs for a bounded time.
set(fuzz_targets pcd_reader config_yaml scenario_yaml vehicle_yaml truth_json perception
                 view_registration)
list(TRANSFORM fuzz_targets PREPEND robustness/fuzz/ OUTPUT_VARIABLE fuzz_sources)
list(TRANSFORM fuzz_sources APPEND _fuzz.cc)
ingress_add_test(fuzz_corpus robustness unit DEPENDS ingress::scenarios ingress_cli
                 DEFINITIONS INGRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_sources(robustness_fuzz_corpus_test PRIVATE ${fuzz_sources})
if(INGRESS_BUILD_FUZZERS)
  add_custom_target(ingress_fuzzers)
  foreach(name ${fuzz_targets})
    add_executable(fuzz_${name} robustness/fuzz/${name}_fuzz.cc)
    target_link_libraries(fuzz_${name} PRIVATE ingress::scenarios ingress_cli
                                               ingress_test_support)
    target_compile_definitions(fuzz_${name} PRIVATE INGRESS_FUZZ_ENTRY)
    ingress_set_compile_options(fuzz_${name})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(ingress_fuzzers fuzz_${name})
  endforeach()
endif()

# The accuracy gates of scenarios/gates.yaml, of realistic_ci.yaml (real-vehicle features) and of
# the paper's scenario, the demo's (every built-in scenario CI can afford), each on a fresh batch.
set(gates_cost 110)  # seconds in a fresh-clone CI run, for CTest's order (COST above)
set(realistic_ci_cost 90)
set(paper_golf_cart_cost 40)
foreach(gated gates realistic_ci paper_golf_cart)
  set(test_name scenarios/gates_scenario)
  if(NOT gated STREQUAL "gates")
    set(test_name scenarios/${gated}_gates)
  endif()
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_COMMAND} -DINGRESS=$<TARGET_FILE:ingress>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/${gated}.yaml
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${gated}_batch
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/gates_scenario_test.cmake)
  set_tests_properties(${test_name} PROPERTIES LABELS accuracy COST ${${gated}_cost})
endforeach()
add_dependencies(ingress_accuracy_tests ingress)

# perception installs alone and a separate project finds it with find_package(ingress).
add_test(NAME package/find_package_perception
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/find_package_test.cmake)
set_tests_properties(package/find_package_perception PROPERTIES LABELS unit)
