# The command line: option parsing, and calls into the library modules.
add_executable(urbanray
  main.cpp output_path.cpp backend_option.cpp progress_bar.cpp render_camera.cpp
  command_info.cpp command_patches.cpp command_import.cpp command_run.cpp command_sun.cpp
  command_weather.cpp command_viewfactors.cpp command_types.cpp command_render.cpp
  command_view.cpp)
target_include_directories(urbanray PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(urbanray PRIVATE urbanray::core urbanray::materials urbanray::sky
                      urbanray::scene urbanray::mesh urbanray::rt urbanray::simulation
                      urbanray::viewfactor urbanray::radiation urbanray::energy urbanray::pipeline
                      urbanray::output urbanray::render urbanray::viewer CLI11::CLI11
                      nlohmann_json::nlohmann_json)
urbanray_target_settings(urbanray)
