# The perception library: Eigen, PCL (and FLANN, which PCL is built on) and yaml-cpp only (DESIGN.md,
# Layers), plus core/ (standard library only) and spatial/ (PCL and FLANN). libpng comes with PCL.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.10 REQUIRED COMPONENTS common features filters io kdtree registration sample_consensus search segmentation)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)

ingress_add_layer(perception
  SOURCES
    best_window.cc
    cabin_profile.cc
    cloud_io.cc
    config.cc
    correlative_search.cc
    dashboard.cc
    floor.cc
    ground.cc
    horizontal_plane.cc
    heightmap.cc
    heightmap_png.cc
    png_image.cc
    part_visibility.cc
    pcd_header.cc
    pedals.cc
    pcl_console.cc
    pipeline.cc
    planar_icp.cc
    scene_vehicle.cc
    seat.cc
    steering_wheel.cc
    stray_points.cc
    summed_area_table.cc
    torus_fit.cc
    vehicle_rectangle.cc
    vehicle_parts.cc
    view_registration.cc
  DEPENDS
    ingress::core Eigen3::Eigen pcl_common
  PRIVATE_DEPENDS
    ingress::spatial pcl_features pcl_filters pcl_io pcl_kdtree pcl_registration
    pcl_sample_consensus pcl_search pcl_segmentation yaml-cpp PNG::PNG)

# In the fuzz preset libFuzzer traces every integer comparison (-fsanitize=fuzzer-no-link): that is
# how it learns the values a reader checks for. In the geometry the comparisons are loop bounds and
# grid checks, a third of a perception fuzz input's time with nothing to learn from, so those
# sources keep their coverage counters but not the tracing; the readers keep both.
if(INGRESS_BUILD_FUZZERS)
  set_source_files_properties(
      best_window.cc cabin_profile.cc correlative_search.cc dashboard.cc floor.cc ground.cc horizontal_plane.cc
      heightmap.cc part_visibility.cc pedals.cc pipeline.cc planar_icp.cc scene_vehicle.cc seat.cc
      steering_wheel.cc stray_points.cc summed_area_table.cc torus_fit.cc vehicle_rectangle.cc
      vehicle_parts.cc view_registration.cc
    PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()

# GCC 12 at -O2 reports a false -Warray-bounds inside Eigen's Umeyama (an SSE load of a
# Vector3f), which PCL's ICP instantiates; the code is Eigen's, not ours. (Appended: setting the
# property would drop the fuzz preset's options above.)
set_property(SOURCE planar_icp.cc APPEND PROPERTY COMPILE_OPTIONS -Wno-array-bounds)

# The public headers, installed with the library: what a program that perceives includes. The
# implementation's own headers are in internal/ and are not installed; no public header includes
# one (the find_package consumer test builds against the installed tree alone).
set_property(TARGET ingress_perception PROPERTY INGRESS_HEADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/cloud_io.h
  ${CMAKE_CURRENT_SOURCE_DIR}/config.h
  ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.h
  ${CMAKE_CURRENT_SOURCE_DIR}/floor.h
  ${CMAKE_CURRENT_SOURCE_DIR}/ground.h
  ${CMAKE_CURRENT_SOURCE_DIR}/ground_plane.h
  ${CMAKE_CURRENT_SOURCE_DIR}/heightmap.h
  ${CMAKE_CURRENT_SOURCE_DIR}/heightmap_png.h
  ${CMAKE_CURRENT_SOURCE_DIR}/part_status.h
  ${CMAKE_CURRENT_SOURCE_DIR}/part_visibility.h
  ${CMAKE_CURRENT_SOURCE_DIR}/pcl_console.h
  ${CMAKE_CURRENT_SOURCE_DIR}/pedals.h
  ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.h
  ${CMAKE_CURRENT_SOURCE_DIR}/registration_types.h
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_vehicle.h
  ${CMAKE_CURRENT_SOURCE_DIR}/seat.h
  ${CMAKE_CURRENT_SOURCE_DIR}/steering_wheel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_rectangle.h
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_parts.h
  ${CMAKE_CURRENT_SOURCE_DIR}/view_registration.h)
