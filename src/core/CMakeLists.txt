configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)
urbanray_module(core
  SOURCES file_location.cpp input_error.cpp atomic_file.cpp number_format.cpp number_parsing.cpp
          resource_path.cpp xml_file.cpp xml_element_reader.cpp physics_settings.cpp colour_map_name.cpp
          text_file.cpp planar_region.cpp text_location.cpp
  PUBLIC_DEPS pugixml::pugixml
  PRIVATE_DEPS GEOS::geos_c
)
target_include_directories(urbanray_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The shipped resources when urbanray runs from its build tree (core/resource_path.h).
target_compile_definitions(urbanray_core PRIVATE
  URBANRAY_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
