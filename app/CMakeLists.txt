# The werkbank command. Each app/cmd_*.cpp registers its subcommands and demo sections
# with the registry in app/registry.hpp, so modules add commands without editing main.cpp.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/werkbank_version.hpp @ONLY)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(werkbank ${app_sources})
target_include_directories(werkbank PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                            ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(werkbank PRIVATE
  werkbank::cli werkbank::web werkbank::eval werkbank::scenarios werkbank::speech werkbank::pipeline werkbank::dialog werkbank::db werkbank::perception werkbank::sim werkbank::reasoning
  werkbank::assembly CLI11::CLI11 nlohmann_json::nlohmann_json ${OpenCV_LIBS})
werkbank_project_options(werkbank)
