urbanray_test(urbanray_materials_tests
  SOURCES construction_test.cpp material_properties_test.cpp
  DEPS urbanray::materials)
