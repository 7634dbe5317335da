# The procedural building-type textures (docs/textures.md): a library that draws them, so the
# tests can compare its output with the committed PNGs, and the program that writes them.
add_library(urbanray_texture_generator STATIC
  noise.cpp skin_geometry.cpp wall_skins.cpp surface_skins.cpp window_design.cpp type_textures.cpp
  surface_textures.cpp)
add_library(urbanray::texture_generator ALIAS urbanray_texture_generator)
# Included as "texture_generator/noise.h" (tools/ is the include root).
target_include_directories(urbanray_texture_generator PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(urbanray_texture_generator PUBLIC urbanray::materials urbanray::core)
urbanray_target_settings(urbanray_texture_generator)

add_executable(urbanray_make_textures main.cpp)
target_link_libraries(urbanray_make_textures PRIVATE urbanray::texture_generator urbanray::core
                      CLI11::CLI11)
urbanray_target_settings(urbanray_make_textures)
