urbanray_module(output
  SOURCES patch_table.cpp scene_summary.cpp
  PUBLIC_DEPS urbanray::core urbanray::materials urbanray::mesh
  PRIVATE_DEPS nlohmann_json::nlohmann_json
)
