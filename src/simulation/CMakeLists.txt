# The simulation pipeline: models joined in order over a typed per-element field state.
urbanray_module(simulation
  SOURCES field_descriptor.cpp field_state.cpp simulation.cpp
  PUBLIC_DEPS urbanray::core urbanray::mesh urbanray::rt urbanray::sky
)
