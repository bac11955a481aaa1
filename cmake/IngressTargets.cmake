# Helpers shared by every layer's CMakeLists: compile options and the layer library itself.

function(ingress_set_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(INGRESS_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(INGRESS_SANITIZERS)
    target_compile_options(${target} PRIVATE -fsanitize=${INGRESS_SANITIZERS}
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=${INGRESS_SANITIZERS})
  endif()
endfunction()

# Unity builds (INGRESS_UNITY_BUILD: the ci and asan presets, which build from a clean tree every
# time): a library's sources compiled in batches of up to 8, each batch parsing the PCL, Eigen and
# MuJoCo headers and instantiating their templates once rather than once a file; the libraries
# compiled in about half the CPU time (a fresh ci build of scenarios/, sensors_sim/ and sim/: 199
# -> 94 CPU-s). A source with its own compile options stays alone (CMake's rule). The dev preset
# compiles file by file, so a file that leans on another's includes or names still fails there.
function(ingress_set_unity_build target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${INGRESS_UNITY_BUILD}
                                             UNITY_BUILD_BATCH_SIZE 8)
endfunction()

# ingress_add_layer(NAME SOURCES ... DEPENDS ... PRIVATE_DEPENDS ...): the library of one top-level
# folder of DESIGN.md, exported as ingress::NAME. DEPENDS are the libraries its headers expose.
# Includes are written from the repository root.
function(ingress_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(ingress_${name} ${ARG_SOURCES})
  add_library(ingress::${name} ALIAS ingress_${name})
  set_target_properties(ingress_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ingress_${name}
                                                   POSITION_INDEPENDENT_CODE ON)
  target_include_directories(ingress_${name} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
  target_link_libraries(ingress_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  target_compile_features(ingress_${name} PUBLIC cxx_std_20)
  ingress_set_compile_options(ingress_${name})
  ingress_set_unity_build(ingress_${name})
endfunction()
