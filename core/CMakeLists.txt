# Vocabulary every layer shares: Result/Error, atomic file writes and a parallel loop. Standard library only, so it
# sits below perception and the harness layers alike and installs with perception.
find_package(Threads REQUIRED)
ingress_add_layer(core SOURCES allocator.cc atomic_file.cc parallel.cc PRIVATE_DEPENDS Threads::Threads)

set_property(TARGET ingress_core PROPERTY INGRESS_HEADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/allocator.h
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.h
  ${CMAKE_CURRENT_SOURCE_DIR}/format.h
  ${CMAKE_CURRENT_SOURCE_DIR}/parallel.h
  ${CMAKE_CURRENT_SOURCE_DIR}/result.h
  ${CMAKE_CURRENT_SOURCE_DIR}/stopwatch.h)
