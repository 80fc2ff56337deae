# The baufix domain: catalogue, grammar, notation, liaison graphs, fusion, plans.
# Pure C++: no OpenCV, no SQLite (checked by werkbank_check_dependencies).
werkbank_module(assembly PRIVATE Boost::headers nlohmann_json::nlohmann_json)
target_compile_definitions(werkbank_assembly PRIVATE
  WERKBANK_DEFAULT_DATA_DIR="${WERKBANK_DATA_DIR}")
