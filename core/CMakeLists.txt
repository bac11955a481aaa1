# Vocabulary every layer shares: Result/Error and atomic file writes. Standard library only, so it
# sits below perception and the harness layers alike and installs with perception.
ingress_add_layer(core SOURCES atomic_file.cc)

set_property(TARGET ingress_core PROPERTY INGRESS_HEADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.h
  ${CMAKE_CURRENT_SOURCE_DIR}/result.h)
