urbanray_module(output
  SOURCES patch_table.cpp scene_summary.cpp forcing_table.cpp
  PUBLIC_DEPS urbanray::core urbanray::materials urbanray::mesh urbanray::sky
  PRIVATE_DEPS nlohmann_json::nlohmann_json
)
