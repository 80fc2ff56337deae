# Google Benchmark programs: bench/<name>.cpp -> werkbank_bench_<name>. Each compares its
# subject with a baseline in the same run.
# They are built by `cmake --build build --target benchmarks`, not by the default (test) build.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_target(benchmarks)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(werkbank_bench_${name} EXCLUDE_FROM_ALL ${source})
  add_dependencies(benchmarks werkbank_bench_${name})
  target_link_libraries(werkbank_bench_${name} PRIVATE
    werkbank::eval werkbank::pipeline werkbank::dialog werkbank::db werkbank::perception werkbank::sim werkbank::reasoning
    werkbank::assembly benchmark::benchmark nlohmann_json::nlohmann_json ${OpenCV_LIBS}
    Boost::headers SQLite::SQLite3 PkgConfig::LIBPQ Eigen3::Eigen)
  target_include_directories(werkbank_bench_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  werkbank_project_options(werkbank_bench_${name})
endforeach()
