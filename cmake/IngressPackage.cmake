# Installs the perception library as a CMake package, so a robot links it alone:
#   find_package(ingress REQUIRED COMPONENTS perception)
#   target_link_libraries(my_node PRIVATE ingress::perception)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(INGRESS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ingress)

foreach(layer core perception)
  get_property(headers TARGET ingress_${layer} PROPERTY INGRESS_HEADERS)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${layer} COMPONENT perception)
endforeach()
# spatial/ is the implementation's (no public header includes it): its library, not its headers.
install(TARGETS ingress_core ingress_spatial ingress_perception EXPORT ingressPerceptionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT perception
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT perception)
install(EXPORT ingressPerceptionTargets NAMESPACE ingress:: FILE ingressPerceptionTargets.cmake
        DESTINATION ${INGRESS_CMAKE_DIR} COMPONENT perception)

configure_package_config_file(cmake/ingressConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/ingressConfig.cmake
                              INSTALL_DESTINATION ${INGRESS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ingressConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ingressConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ingressConfigVersion.cmake
        DESTINATION ${INGRESS_CMAKE_DIR} COMPONENT perception)
