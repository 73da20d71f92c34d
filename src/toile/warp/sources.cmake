# warp/: control meshes, the curves through them, the two-pass mesh warp and
# the one-pass inverse-bilinear warp, and the sampling maps they make.
toile_module(warp
  SOURCES warp/control_mesh.cpp warp/curve.cpp warp/inverse_bilinear_warp.cpp
          warp/sampling_map.cpp warp/two_pass_warp.cpp
  DEPENDS toile_base toile_geometry toile::opencv
  PRIVATE_DEPENDS TBB::tbb)
