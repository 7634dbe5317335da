urbanray_module(materials
  SOURCES material_catalog.cpp construction.cpp material_properties.cpp
  PUBLIC_DEPS urbanray::core
)
