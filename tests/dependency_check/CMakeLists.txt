# A miniature werkbank: the real module rules (cmake/WerkbankModules.cmake) applied to
# modules with one empty source each, plus one link chosen by CASE. The real check must
# accept CASE=allowed and stop every other case at configure time.
cmake_minimum_required(VERSION 3.25)
project(dependency_check LANGUAGES CXX)
list(APPEND CMAKE_MODULE_PATH ${MODULES})
include(WerkbankModules)

# Stand-ins for the third-party imported targets, with their real names.
add_library(opencv_core INTERFACE)
add_library(SQLite::SQLite3 INTERFACE IMPORTED)
add_library(Boost::headers INTERFACE IMPORTED)

foreach(m core assembly reasoning perception sim pipeline scenarios web)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${m}/src ${CMAKE_BINARY_DIR}/${m}/include)
  file(WRITE ${CMAKE_BINARY_DIR}/${m}/src/${m}.cpp "int ${m}_symbol() { return 0; }\n")
endforeach()

function(module name)
  set(CMAKE_CURRENT_SOURCE_DIR ${CMAKE_BINARY_DIR}/${name})
  werkbank_module(${name} ${ARGN})
endfunction()

module(core)
module(assembly PUBLIC werkbank::core PRIVATE Boost::headers)
module(reasoning PUBLIC werkbank::assembly)
module(sim PUBLIC werkbank::reasoning opencv_core)
module(perception PUBLIC werkbank::reasoning opencv_core)
module(pipeline PUBLIC werkbank::perception werkbank::reasoning opencv_core)
# Generators meet the Workbench only here.
module(scenarios PUBLIC werkbank::pipeline werkbank::sim opencv_core)
module(web PUBLIC werkbank::pipeline)

if(CASE STREQUAL "upward")
  target_link_libraries(werkbank_reasoning PRIVATE werkbank_perception)
elseif(CASE STREQUAL "opencv_in_assembly")
  target_link_libraries(werkbank_assembly PRIVATE opencv_core)
elseif(CASE STREQUAL "sqlite_in_assembly")
  target_link_libraries(werkbank_assembly PUBLIC SQLite::SQLite3)
elseif(CASE STREQUAL "perception_to_sim")
  # Generators and recognisers sit side by side; scenarios/ and eval/ bring them together.
  target_link_libraries(werkbank_perception PRIVATE werkbank_sim)
elseif(CASE STREQUAL "sim_to_perception")
  target_link_libraries(werkbank_sim PRIVATE werkbank_perception)
elseif(CASE STREQUAL "pipeline_to_sim")
  # The Workbench runs recognisers; generated sources are scenarios/'s.
  target_link_libraries(werkbank_pipeline PRIVATE werkbank_sim)
elseif(CASE STREQUAL "web_to_sim")
  # A simulated session reaches the web view from app/, through scenarios/.
  target_link_libraries(werkbank_web PRIVATE werkbank_sim)
elseif(CASE STREQUAL "core_to_assembly")
  target_link_libraries(werkbank_core PRIVATE werkbank_assembly)
elseif(CASE STREQUAL "opencv_in_reasoning")
  target_link_libraries(werkbank_reasoning PRIVATE opencv_core)
endif()

werkbank_check_dependencies()
