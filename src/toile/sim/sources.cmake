target_sources(toile_core PRIVATE
  sim/cloth_model.cpp
  sim/cloth_solver.cpp
  sim/cloth_state.cpp
  sim/fabric_properties.cpp
  sim/garment_cloth.cpp
  sim/grid_cloth.cpp
  sim/sewing.cpp
  sim/spring_coloring.cpp
)
