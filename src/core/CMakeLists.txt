configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)
urbanray_module(core
  SOURCES file_location.cpp input_error.cpp atomic_file.cpp number_format.cpp number_parsing.cpp
)
target_include_directories(urbanray_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
