#pragma once
// Loading a domain's data file, shared by the recognition domain (domain.json) and the action
// domain (actions.json): read a file and parse it with its folder as the base of relative
// paths, and find a domain given as a name under data/domains/, a file or a folder.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "werkbank/core/data_files.hpp"
#include "werkbank/core/result.hpp"

namespace werkbank::perception::internal {

// D::parse(text, file, folder), with `file` remembered in the result. `what` names the kind
// of file in the message when it cannot be read ("domain", "action domain").
template <class D>
Result<D> load_domain_file(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) return Error{"cannot read " + what + " file " + file.string()};
  std::stringstream text;
  text << in.rdbuf();
  auto d = D::parse(text.str(), file.string(), file.parent_path());
  if (d) d.value().file = file;
  return d;
}

// What `--domain NAME|FILE` means in every command: a NAME — a word without '/' that does not
// end in ".json" — is data/domains/NAME/`file_name`, even when a folder of that name lies in
// the working directory; anything else is a path, a file or a folder holding `file_name`
// ("./kitchen", "kitchen/actions.json", "kitchen.json").
inline bool is_domain_name(const std::string& name_or_path) {
  const std::string json = ".json";
  return !name_or_path.empty() && name_or_path.find('/') == std::string::npos &&
         !(name_or_path.size() >= json.size() &&
           name_or_path.compare(name_or_path.size() - json.size(), json.size(), json) == 0);
}

inline Result<std::filesystem::path> find_domain_file(const std::string& name_or_path,
                                                      const std::string& file_name,
                                                      const std::string& what) {
  const std::filesystem::path p(name_or_path);
  if (is_domain_name(name_or_path)) {
    const auto named = data_file("domains/" + name_or_path + "/" + file_name);
    if (std::filesystem::exists(named)) return named;
    return Error{"no " + what + " '" + name_or_path + "': no " + named.string() +
                 " (a file or folder of your own: give it with a '/', ./" + name_or_path +
                 ", or ending .json)"};
  }
  if (std::filesystem::is_directory(p)) {
    if (std::filesystem::exists(p / file_name)) return p / file_name;
    return Error{"no " + what + " in the folder " + name_or_path + ": it holds no " + file_name};
  }
  if (std::filesystem::exists(p)) return p;
  return Error{"no " + what + " '" + name_or_path + "': no such file or folder"};
}

}  // namespace werkbank::perception::internal
