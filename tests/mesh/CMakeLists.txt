urbanray_test(urbanray_mesh_tests
  SOURCES
    mesh_test_scenes.cpp
    mesh_invariants.cpp
    polygon_test.cpp
    patch_grid_test.cpp
    trapezoid_clip_test.cpp
    slab_decomposition_test.cpp
    face_frame_test.cpp
    face_area_test.cpp
    patch_test.cpp
    primitive_test.cpp
    random_footprint_test.cpp
    detailed_elements_test.cpp
    merged_primitives_test.cpp
    courtyard_test.cpp
  DEPS urbanray::mesh urbanray::materials urbanray::core urbanray_test_support TBB::tbb)
target_include_directories(urbanray_mesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
