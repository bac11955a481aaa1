# The perception library: Eigen, PCL and yaml-cpp only (DESIGN.md, Layers), plus core/ (standard
# library only). libpng comes with PCL.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.10 REQUIRED COMPONENTS common io sample_consensus search segmentation)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)

ingress_add_layer(perception
  SOURCES
    cloud_io.cc
    config.cc
    correlative_search.cc
    ground.cc
    heightmap.cc
    heightmap_png.cc
    png_image.cc
    pcd_header.cc
    scene_vehicle.cc
    summed_area_table.cc
    vehicle_rectangle.cc
  DEPENDS
    ingress::core Eigen3::Eigen pcl_common
  PRIVATE_DEPENDS
    pcl_io pcl_sample_consensus pcl_search pcl_segmentation yaml-cpp PNG::PNG)

# The public headers, installed with the library.
set_property(TARGET ingress_perception PROPERTY INGRESS_HEADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/cloud_io.h
  ${CMAKE_CURRENT_SOURCE_DIR}/config.h
  ${CMAKE_CURRENT_SOURCE_DIR}/correlative_search.h
  ${CMAKE_CURRENT_SOURCE_DIR}/ground.h
  ${CMAKE_CURRENT_SOURCE_DIR}/heightmap.h
  ${CMAKE_CURRENT_SOURCE_DIR}/heightmap_png.h
  ${CMAKE_CURRENT_SOURCE_DIR}/pcd_header.h
  ${CMAKE_CURRENT_SOURCE_DIR}/png_image.h
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_vehicle.h
  ${CMAKE_CURRENT_SOURCE_DIR}/summed_area_table.h
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_rectangle.h)
