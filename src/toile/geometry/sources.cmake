# geometry/: polygon helpers templated on the point type, shared by the
# mapping regions (OpenCV points), the pattern pieces and the avatar's
# sections (Eigen points); monotone cubic slopes, shared by the warp's mesh
# curves and the avatar's profiles. Header only.
toile_module(geometry)
