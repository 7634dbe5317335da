if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  file(GLOB URBANRAY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(urbanray ${URBANRAY_CLI_SOURCES})
  target_link_libraries(urbanray PRIVATE urbanray::scene urbanray::mesh urbanray::rt
                        urbanray::materials urbanray::core CLI11::CLI11 nlohmann_json::nlohmann_json)
  urbanray_target_settings(urbanray)
endif()
