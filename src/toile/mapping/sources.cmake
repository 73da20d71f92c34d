# mapping/: regions and their masks, fabrics (images and procedural),
# placement, the per-region caches and rendering, the mapping document.
toile_module(mapping
  SOURCES mapping/document.cpp mapping/fabric.cpp mapping/mapper.cpp mapping/fabric_placement.cpp
          mapping/procedural_fabric.cpp mapping/region.cpp mapping/region_render.cpp
          mapping/sample_scene.cpp
  DEPENDS toile_image toile_warp toile_geometry
  PRIVATE_DEPENDS TBB::tbb pugixml::pugixml)
