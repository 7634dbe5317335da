urbanray_test(urbanray_output_tests
  SOURCES number_format_test.cpp patch_table_test.cpp
  DEPS urbanray::output)
