# Placeholder until the module's sources land: header-only.
add_library(urbanray_rt INTERFACE)
add_library(urbanray::rt ALIAS urbanray_rt)
target_include_directories(urbanray_rt INTERFACE ${PROJECT_SOURCE_DIR}/src)
