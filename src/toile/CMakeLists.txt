# The core libraries: no Qt, no GUI code. One static library per module
# folder, toile_<module>, linked along the dependency graph of
# docs/architecture.md only; each module's headers are reachable only from
# the modules that depend on it (cmake/ToileModule.cmake). The modules are
# listed from the bottom of the graph up.

# base: errors, atomic file writes and small helpers every module may use.
toile_module(base SOURCES file_io.cpp
             HEADERS error.hpp file_io.hpp fast_math.hpp disjoint_sets.hpp)

foreach(module geometry image warp mapping pattern mesh collide sim avatar render drape catalog)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/sources.cmake)
endforeach()
