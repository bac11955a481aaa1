# The simulated sensors (DESIGN.md, Layers: sim, models). Their clouds are PCL point clouds.
find_package(PCL 1.10 REQUIRED COMPONENTS common)

ingress_add_layer(sensors_sim
  SOURCES
    hokuyo.cc
    sensor_poses.cc
    xtion.cc
  DEPENDS
    ingress::sim pcl_common)
