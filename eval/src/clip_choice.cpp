#include "werkbank/eval/clip_choice.hpp"

#include <algorithm>

#include "werkbank/core/data_files.hpp"

namespace werkbank::eval {

Result<ClipChoice> choose_hand_clips(const std::string& data, ClipSet set,
                                     const std::vector<std::string>& names) {
  const std::filesystem::path dir = data.empty() ? shared_data_directory() / "person/something-else"
                                                 : std::filesystem::path(data);
  auto all = load_something_else(dir);
  if (!all) return all.error();
  ClipChoice choice{names.empty() ? select_clips(*all, set) : std::vector<HandClip>{},
                    names.empty() ? to_string(set) : ""};
  for (const auto& name : names) {
    auto it = std::find_if(all->begin(), all->end(), [&](const auto& c) { return c.name == name; });
    if (it == all->end()) return Error{"no clip " + name + " in " + dir.string()};
    choice.clips.push_back(*it);
    choice.set += (choice.set.empty() ? "" : " ") + name;
  }
  return choice;
}

}  // namespace werkbank::eval
