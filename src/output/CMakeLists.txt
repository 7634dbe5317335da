urbanray_module(output
  SOURCES patch_table.cpp scene_summary.cpp forcing_table.cpp viewfactor_tables.cpp
    element_field_view.cpp patch_mean.cpp vtk_polydata.cpp element_series.cpp sensor_table.cpp element_table.cpp
  PUBLIC_DEPS urbanray::core urbanray::materials urbanray::scene urbanray::mesh urbanray::sky
              urbanray::viewfactor
  PRIVATE_DEPS nlohmann_json::nlohmann_json pugixml::pugixml
)
