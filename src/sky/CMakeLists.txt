# The sky module: sun position (NREL SPA), weather files, clear-sky and sky-radiance models,
# and the simulation period and weather source a scene asks for.
urbanray_module(sky
  SOURCES
    # Sun position and time.
    local_time.cpp delta_t.cpp solar_position.cpp solar_position_terms.cpp
    # Weather files (EPW, UMEP met) and their hourly series.
    weather_text.cpp weather_series.cpp epw_reader.cpp umep_met_reader.cpp weather_gaps.cpp
    # Sky models.
    clear_sky.cpp diffuse_split.cpp sky_longwave.cpp perez_sky.cpp air_temperature_cycle.cpp
    cloud_cover.cpp
    # The period and the weather source of a simulation.
    simulation_period.cpp forcing.cpp
  PUBLIC_DEPS urbanray::core
)
