# image/: image I/O (OpenCV, with libwebp's header check), the HSI colour
# model and the photo's shading maps.
toile_module(image
  SOURCES image/color.cpp image/hsi.cpp image/image_io.cpp image/shading.cpp
  DEPENDS toile_base toile::opencv
  PRIVATE_DEPENDS TBB::tbb PkgConfig::WebP)
