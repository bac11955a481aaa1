# Exact nearest-neighbour queries on point clouds (FLANN's k-d tree, queried one point at a time)
# and the PCL pieces built on them: a search method for PCL's features, ICP's correspondences.
# Shared by perception and the simulated sensors; PCL and FLANN only, so it installs with
# perception (the library only: no public header includes these).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.10 REQUIRED COMPONENTS common registration search)

ingress_add_layer(spatial
  SOURCES
    nearest_point_correspondences.cc
    point_index.cc
  DEPENDS
    Eigen3::Eigen pcl_common pcl_registration pcl_search FLANN::FLANN)

