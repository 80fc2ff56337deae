#pragma once
// Loading a domain's data file, shared by the recognition domain (domain.json) and the action
// domain (actions.json): read a file and parse it with its folder as the base of relative
// paths, and find a domain given as a file, a folder or a name under data/domains/.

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

// `name_or_path` as a folder (its `file_name`), a file, or data/domains/NAME/`file_name`.
inline Result<std::filesystem::path> find_domain_file(const std::string& name_or_path,
                                                      const std::string& file_name,
                                                      const std::string& what) {
  const std::filesystem::path p(name_or_path);
  if (std::filesystem::is_directory(p)) return p / file_name;
  if (std::filesystem::exists(p)) return p;
  const auto named = data_file("domains/" + name_or_path + "/" + file_name);
  if (std::filesystem::exists(named)) return named;
  return Error{"no " + what + " '" + name_or_path + "': neither a file, a folder nor " +
               named.string()};
}

}  // namespace werkbank::perception::internal
