# What every module shares: Result/Status, where the data files are, JSON Lines reading.
# Standard C++ only; no third-party library.
werkbank_module(core)
target_compile_definitions(werkbank_core PRIVATE
  WERKBANK_DEFAULT_DATA_DIR="${WERKBANK_DATA_DIR}")
