# Third-party libraries, all from Debian 12 packages (see scripts/setup-debian).

find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# The catalog's embedded database (catalog/); CMake's FindSQLite3 module.
find_package(SQLite3 REQUIRED)

# Debian's split OpenCV -dev packages (core, imgproc, imgcodecs) ship no CMake
# config; only the monolithic libopencv-dev does, and it pulls in ~200 packages.
# Find the three modules we use by hand.
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(toile_opencv INTERFACE)
target_include_directories(toile_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIR})
foreach(module core imgproc imgcodecs)
  find_library(OpenCV_${module}_LIBRARY opencv_${module} REQUIRED)
  target_link_libraries(toile_opencv INTERFACE ${OpenCV_${module}_LIBRARY})
endforeach()
add_library(toile::opencv ALIAS toile_opencv)

# libwebp, behind OpenCV's WebP decoder: image_io asks it, as that decoder
# does, whether a WebP's header is readable before OpenCV sees the data.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WebP REQUIRED IMPORTED_TARGET libwebp)

# Assimp reads the mesh formats of 3D tools (mesh/mesh_import.cpp).
find_package(assimp CONFIG REQUIRED)

# Offscreen rendering (render/): glvnd's libOpenGL and libEGL, with Mesa's
# EGL and llvmpipe behind them where there is no GPU.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# The desktop app (src/studio) and its QTest tests; Debian's qt6-base-dev.
if(TOILE_BUILD_STUDIO)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Concurrent Test)
endif()
