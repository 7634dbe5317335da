# Placeholder until the module's sources land: header-only.
add_library(urbanray_mesh INTERFACE)
add_library(urbanray::mesh ALIAS urbanray_mesh)
target_include_directories(urbanray_mesh INTERFACE ${PROJECT_SOURCE_DIR}/src)
