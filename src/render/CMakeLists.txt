# The render module: camera rays into the same mesh, face layouts and element fields the
# physics uses -> visual and false-colour images (docs/rendering.md).
urbanray_module(render
  SOURCES
    camera.cpp
    srgb.cpp
    image_film.cpp
    colour_maps.cpp
    colour_map.cpp
    bitmap_font.cpp
    colour_bar.cpp
    visual_settings.cpp
    mip_texture.cpp
    surface_appearance.cpp
    camera_samples.cpp
    renderer.cpp
    render_mode.cpp
  PUBLIC_DEPS urbanray::core urbanray::materials urbanray::mesh urbanray::rt
  PRIVATE_DEPS TBB::tbb
)
