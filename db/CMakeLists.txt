# The assembly database on SQLite. Nothing else in werkbank touches SQL.
werkbank_module(db PUBLIC werkbank::reasoning
                   PRIVATE SQLiteCpp SQLite::SQLite3 nlohmann_json::nlohmann_json)
