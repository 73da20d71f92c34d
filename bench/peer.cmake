# The side-by-side benchmark with Blender's cloth (issue 4): peer_export
# writes the body, the unsewn garment and its setup for bench/blender_drape.py
# and drapes the same garment with Toile; scripts/bench-blender runs both.
add_executable(peer_export peer_export.cpp)
target_link_libraries(peer_export PRIVATE toile_drape toile_base toile_warnings TBB::tbb)
target_compile_definitions(peer_export PRIVATE
  TOILE_PEER_DEFAULT_BODY="${PROJECT_SOURCE_DIR}/../shared/data/bodies/garmentcode_mean_female.obj")
