add_executable(urbanray
  main.cpp output_path.cpp backend_option.cpp command_info.cpp command_patches.cpp command_import.cpp
  command_run.cpp command_sun.cpp command_weather.cpp command_viewfactors.cpp
  field_recorder.cpp progress_bar.cpp run_pipeline.cpp run_outputs.cpp
  command_types.cpp
  command_render.cpp render_camera.cpp render_inputs.cpp render_time.cpp
  command_view.cpp view_camera.cpp viewer_source.cpp)
target_include_directories(urbanray PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(urbanray PRIVATE urbanray::output urbanray::scene urbanray::mesh
                      urbanray::rt urbanray::sky urbanray::materials urbanray::core
                      urbanray::viewfactor urbanray::radiation urbanray::energy
                      urbanray::simulation urbanray::render urbanray::viewer CLI11::CLI11 nlohmann_json::nlohmann_json)
urbanray_target_settings(urbanray)
