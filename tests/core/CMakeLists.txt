urbanray_test(urbanray_core_tests
  SOURCES file_location_test.cpp atomic_file_test.cpp material_catalog_test.cpp number_format_test.cpp
          check_test.cpp split_mix64_test.cpp physics_settings_test.cpp planar_region_test.cpp
  DEPS urbanray::core urbanray::materials)
