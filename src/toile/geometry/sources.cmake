# geometry/: polygon helpers templated on the point type, shared by the
# mapping regions (OpenCV points), the pattern pieces and the avatar's
# sections (Eigen points). Header only.
toile_module(geometry)
