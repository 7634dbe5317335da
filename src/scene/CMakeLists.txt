# The scene module: scene files (docs/scene-format.md) and QUIC QU_buildings.inp -> Scene.
urbanray_module(scene
  SOURCES
    building_builder.cpp
    city_assignment.cpp
    city_builder.cpp
    footprint.cpp
    type_share_flow.cpp
    material_lookup.cpp
    number_parsing.cpp
    planar_polygon.cpp
    quic_buildings_file.cpp
    quic_import.cpp
    scene_builder.cpp
    scene_description_reader.cpp
    scene_loader.cpp
    weather_builder.cpp
  PUBLIC_DEPS urbanray::core urbanray::materials urbanray::sky
  PRIVATE_DEPS pugixml::pugixml
)
