# The baufix domain: catalogue, grammar, notation, liaison graphs, fusion, plans.
# Pure C++: no OpenCV, no SQLite (checked by werkbank_check_dependencies).
werkbank_module(assembly PUBLIC werkbank::core
                         PRIVATE Boost::headers nlohmann_json::nlohmann_json)
