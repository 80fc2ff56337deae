# Text dialog: understanding, reference resolution, naming, guidance, plan verification.
werkbank_module(dialog PUBLIC werkbank::db werkbank::reasoning
                       PRIVATE nlohmann_json::nlohmann_json)
