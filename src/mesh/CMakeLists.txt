urbanray_module(mesh
  SOURCES
    surface_kind.cpp
    polygon.cpp
    patch_grid.cpp
    face_builder.cpp
    slab_decomposition.cpp
    trapezoid_clip.cpp
    face_patcher.cpp
    mesh.cpp
    element.cpp
    merged_primitives.cpp
    shared_walls.cpp
    terrain_pieces.cpp
  PUBLIC_DEPS urbanray::core urbanray::materials urbanray::scene
  PRIVATE_DEPS TBB::tbb
)
