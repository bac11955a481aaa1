# The simulated sensors (DESIGN.md, Layers: sim, models). Their clouds are PCL point clouds.
find_package(PCL 1.10 REQUIRED COMPONENTS common features filters io registration search)

ingress_add_layer(sensors_sim
  SOURCES
    depth_camera.cc
    depth_cloud.cc
    frame_alignment.cc
    heads.cc
    hokuyo.cc
    mid360.cc
    offset_view.cc
    realsense.cc
    sensor_poses.cc
    simulation_settings.cc
    tsdf_volume.cc
    pose_graph.cc
    walkaround.cc
    xtion.cc
  DEPENDS
    ingress::sim ingress::spatial pcl_common pcl_features pcl_filters pcl_io pcl_registration pcl_search)

# GCC 12 at -O2 reports a false -Warray-bounds inside Eigen's Umeyama (an SSE load of a
# Vector3f), which PCL's ICP instantiates; the code is Eigen's, not ours.
set_source_files_properties(frame_alignment.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
