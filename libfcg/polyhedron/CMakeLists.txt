fcg_part(polyhedron
  SOURCES polyhedron.cpp face_merge.cpp face_boundary.cpp polygon2d.cpp nearest_face.cpp surface_hint.cpp
  DEPS fcg_mesh fcg_common)
