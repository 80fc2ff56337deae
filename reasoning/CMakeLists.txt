# The symbolic layer: part memory, two-hand model, action rules, scene state. No OpenCV.
werkbank_module(reasoning PUBLIC werkbank::assembly PRIVATE nlohmann_json::nlohmann_json)
