urbanray_module(materials
  SOURCES material_catalog.cpp
  PUBLIC_DEPS urbanray::core
)
