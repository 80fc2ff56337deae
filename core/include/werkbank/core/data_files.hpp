#pragma once
// Where werkbank's data files (data/ in the repository) are found at run time:
// $WERKBANK_DATA when set, else the data/ folder of the source tree the program was built
// from. Every module above assembly uses this to find its default data files.

#include <filesystem>
#include <string_view>

namespace werkbank {

std::filesystem::path data_directory();

// data_directory() / relative, e.g. data_file("parts.json").
std::filesystem::path data_file(std::string_view relative);

// ../shared/data next to the project, or $WERKBANK_SHARED_DATA: the real data sets that
// evaluations and tests read (never copied into the repository). May not exist.
std::filesystem::path shared_data_directory();

}  // namespace werkbank
