# sim/: the mass-spring cloth: its model and state, fabric presets, the
# explicit (Provot) and XPBD solvers, sewing (unload/load phases) and the
# merging of sewn pieces.
toile_module(sim
  SOURCES sim/cloth_model.cpp sim/cloth_solver.cpp sim/cloth_state.cpp sim/fabric_properties.cpp
          sim/garment_cloth.cpp sim/grid_cloth.cpp sim/sewing.cpp sim/spring_coloring.cpp
  DEPENDS toile_pattern toile_collide toile_geometry TBB::tbb)
