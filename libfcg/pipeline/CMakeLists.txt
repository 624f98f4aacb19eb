# Grasp pipeline (paper sections 4.2-6, ALGORITHM.md sections 2-5): edge
# margin, face sets, position, quality, contacts, verification.
fcg_part(pipeline
  SOURCES options.cpp shrunk_faces.cpp face_axis.cpp position.cpp quality.cpp candidate_bound.cpp spread_order.cpp search_order.cpp contacts.cpp check.cpp verify_batch.cpp symmetry.cpp planner.cpp
  DEPS fcg_polyhedron fcg_orientation fcg_geometry fcg_verify fcg_common)
