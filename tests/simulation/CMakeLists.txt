urbanray_test(urbanray_simulation_tests
  SOURCES simulation_test.cpp field_descriptor_test.cpp
  DEPS urbanray::simulation urbanray::rt)
