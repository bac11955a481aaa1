# Vocabulary every layer shares: Result/Error, contract checks, atomic file writes, a parallel loop and the
# settings table every configuration tree is read through. The standard library, plus yaml-cpp behind
# settings_table.cc, so it sits below perception and the harness layers alike and installs with perception.
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
ingress_add_layer(core SOURCES allocator.cc atomic_file.cc check.cc parallel.cc settings_table.cc
  PRIVATE_DEPENDS Threads::Threads yaml-cpp)

set_property(TARGET ingress_core PROPERTY INGRESS_HEADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/allocator.h
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.h
  ${CMAKE_CURRENT_SOURCE_DIR}/check.h
  ${CMAKE_CURRENT_SOURCE_DIR}/format.h
  ${CMAKE_CURRENT_SOURCE_DIR}/parallel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/result.h
  ${CMAKE_CURRENT_SOURCE_DIR}/settings_table.h
  ${CMAKE_CURRENT_SOURCE_DIR}/stopwatch.h)
