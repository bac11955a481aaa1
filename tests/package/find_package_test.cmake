# Installs the perception component of the build tree into a fresh prefix, then configures, builds
# and runs a separate project that finds it with find_package(ingress COMPONENTS perception).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --component perception
                        --prefix ${prefix}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installing the perception component failed")
endif()
if(EXISTS ${prefix}/include/tools OR EXISTS ${prefix}/bin)
  message(FATAL_ERROR "the perception component installed more than perception")
endif()
# Only the public headers: the implementation's (perception/internal/) stay in the source tree,
# so the consumer below builds against the public interface alone.
if(EXISTS ${prefix}/include/perception/internal)
  message(FATAL_ERROR "implementation headers (perception/internal/) were installed")
endif()
file(GLOB installed_perception_headers RELATIVE ${prefix}/include/perception
     ${prefix}/include/perception/*.h)
foreach(header pcd_header.h png_image.h summed_area_table.h particle_filter.h planar_icp.h
               correlative_search.h horizontal_plane.h torus_fit.h)
  list(FIND installed_perception_headers ${header} found)
  if(NOT found EQUAL -1)
    message(FATAL_ERROR "implementation header ${header} was installed")
  endif()
endforeach()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/consumer -G Ninja
                        -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "find_package(ingress COMPONENTS perception) failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building against the installed perception library failed")
endif()
execute_process(COMMAND ${WORK_DIR}/consumer/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "floor.z_max: 0.5.*vehicle: 2\\.[345][0-9]* x 1\\.[123]")
  message(FATAL_ERROR "the consumer did not run as expected (rc ${rc}): ${out}")
endif()
