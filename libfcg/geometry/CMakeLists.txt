# Bounded convex polytopes and the exact operations the position, quality and
# contact stages need (clip, intersect, prism, sweep, projection, hull).
fcg_part(geometry
  SOURCES
    tolerance.cpp
    types.cpp
    validate.cpp
    basis.cpp
    polygon2.cpp
    flat.cpp
    clip.cpp
    polytope.cpp
    prism.cpp
    projection.cpp
    hull.cpp
    hull_measure.cpp
  DEPS fcg_common
  PRIVATE_DEPS Qhull::qhull_r)
