# The assembly database on SQLite (embedded, the default) or PostgreSQL (libpq, a server for
# many workbenches). Nothing else in werkbank touches SQL.
# db stores session events as JSON text, so it needs only assembly/ (notation, liaison
# graphs, AssemblyStore); reasoning runs a plan before `werkbank db add --plan` stores it.
werkbank_module(db PUBLIC werkbank::assembly
                   PRIVATE werkbank::reasoning SQLiteCpp SQLite::SQLite3 PkgConfig::LIBPQ nlohmann_json::nlohmann_json)
# g++ 12 reports false -Wrestrict warnings in std::string concatenation (GCC bug 105329).
target_compile_options(werkbank_db PRIVATE -Wno-restrict)
