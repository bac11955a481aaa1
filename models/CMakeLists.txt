# The vehicle models: catalog, parametric geometry, ground truth, URDF and MJCF (DESIGN.md, Layers:
# Eigen and urdfdom; yaml-cpp reads the catalog, nlohmann-json writes truth.json).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp 5 REQUIRED)  # STL and OBJ meshes of imported vehicles
find_package(tinyxml2 REQUIRED)  # MJCF models of imported vehicles

ingress_add_layer(models
  SOURCES
    catalog.cc
    feature_parts.cc
    mesh_export.cc
    mjcf.cc
    model_pieces.cc
    primitive_shapes.cc
    spec_jitter.cc
    triangle_mesh.cc
    urdf.cc
    vehicle_features.cc
    vehicle_geometry.cc
    vehicle_layout.cc
    vehicle_spec.cc
    vehicle_import.cc
    vehicle_labels.cc
    vehicle_truth.cc
    vehicle_views.cc
  DEPENDS
    ingress::core Eigen3::Eigen
  PRIVATE_DEPENDS
    yaml-cpp nlohmann_json::nlohmann_json urdfdom::urdfdom_model assimp::assimp
    tinyxml2::tinyxml2)
target_compile_definitions(ingress_models PRIVATE
  INGRESS_CATALOG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/catalog")
