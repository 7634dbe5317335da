urbanray_test(urbanray_output_tests
  SOURCES patch_table_test.cpp
  DEPS urbanray::output)
