urbanray_test(urbanray_sky_sun_tests
  SOURCES local_time_test.cpp solar_position_test.cpp
  DEPS urbanray::sky)
urbanray_test(urbanray_sky_weather_tests
  SOURCES epw_reader_test.cpp umep_met_reader_test.cpp weather_gaps_test.cpp
  DEPS urbanray::sky)
urbanray_test(urbanray_sky_model_tests
  SOURCES clear_sky_test.cpp diffuse_split_test.cpp sky_longwave_test.cpp perez_sky_test.cpp
          air_temperature_cycle_test.cpp cloud_cover_test.cpp
  DEPS urbanray::sky)
urbanray_test(urbanray_sky_forcing_tests
  SOURCES forcing_test.cpp
  DEPS urbanray::sky)
