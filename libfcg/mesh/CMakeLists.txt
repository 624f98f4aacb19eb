fcg_part(mesh
  SOURCES assimp_reader.cpp import_guard.cpp reader_message.cpp ply_check.cpp importer_frames.cpp large_stack.cpp weld.cpp edge_uses.cpp surface_repair.cpp mass_properties.cpp
  DEPS fcg_common
  PRIVATE_DEPS assimp::assimp)
