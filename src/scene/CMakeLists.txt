# Placeholder until the module's sources land: header-only.
add_library(urbanray_scene INTERFACE)
add_library(urbanray::scene ALIAS urbanray_scene)
target_include_directories(urbanray_scene INTERFACE ${PROJECT_SOURCE_DIR}/src)
