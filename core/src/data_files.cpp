#include "werkbank/core/data_files.hpp"

#include <cstdlib>

namespace werkbank {

std::filesystem::path data_directory() {
  if (const char* env = std::getenv("WERKBANK_DATA"); env != nullptr && *env != '\0') {
    return env;
  }
  return WERKBANK_DEFAULT_DATA_DIR;
}

std::filesystem::path data_file(std::string_view relative) {
  return data_directory() / std::filesystem::path(relative);
}

std::filesystem::path shared_data_directory() {
  if (const char* env = std::getenv("WERKBANK_SHARED_DATA"); env != nullptr && *env != '\0') {
    return env;
  }
  // The project root is data/..; shared/ sits next to the project root.
  return std::filesystem::path(WERKBANK_DEFAULT_DATA_DIR).parent_path().parent_path() / "shared" /
         "data";
}

}  // namespace werkbank
