#include "werkbank/assembly/catalogue.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/core/enum_words.hpp"
#include "werkbank/core/json_problems.hpp"

namespace werkbank::assembly {

namespace {

constexpr core::EnumWords<PartFunction, 3> kFunctionWords{{{
    {PartFunction::bolt, "bolt"},
    {PartFunction::misc, "misc"},
    {PartFunction::nut, "nut"},
}}};

}  // namespace

std::string_view to_string(PartFunction function) { return kFunctionWords.word(function); }

namespace {

using nlohmann::json;

// Collects the first error of an entry with its location.
class EntryReader {
 public:
  EntryReader(const json& entry, std::string where) : entry_(entry), where_(std::move(where)) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

  std::string text(const char* field, bool required = true) {
    if (failed()) return {};
    auto it = entry_.find(field);
    if (it == entry_.end()) {
      if (required) fail(field, "is missing");
      return {};
    }
    if (!it->is_string() || it->get<std::string>().empty()) {
      fail(field, "must be a non-empty string, got " + it->dump());
      return {};
    }
    return it->get<std::string>();
  }

  int count(const char* field) {
    if (failed()) return 0;
    auto it = entry_.find(field);
    if (it == entry_.end()) return fail(field, "is missing"), 0;
    if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() > 100) {
      return fail(field, "must be an integer in [0,100], got " + it->dump()), 0;
    }
    return it->get<int>();
  }

  double length(const char* field, bool required) {
    if (failed()) return 0;
    auto it = entry_.find(field);
    if (it == entry_.end()) {
      if (required) fail(field, "is missing");
      return 0;
    }
    if (!it->is_number() || it->get<double>() < 0) {
      return fail(field, "must be a number >= 0, got " + it->dump()), 0;
    }
    return it->get<double>();
  }

  bool flag(const char* field) {
    if (failed()) return false;
    auto it = entry_.find(field);
    if (it == entry_.end()) return false;
    if (!it->is_boolean()) return fail(field, "must be true or false, got " + it->dump()), false;
    return it->get<bool>();
  }

  std::vector<std::string> words(const char* field, bool required) {
    if (failed()) return {};
    auto it = entry_.find(field);
    if (it == entry_.end()) {
      if (required) fail(field, "is missing");
      return {};
    }
    if (!it->is_array() || (required && it->empty())) {
      return fail(field, "must be a non-empty array of strings"), std::vector<std::string>{};
    }
    std::vector<std::string> out;
    for (const auto& w : *it) {
      if (!w.is_string() || w.get<std::string>().empty()) {
        return fail(field, "must hold only non-empty strings, got " + w.dump()),
               std::vector<std::string>{};
      }
      out.push_back(w.get<std::string>());
    }
    return out;
  }

  void fail(const std::string& field, const std::string& what) {
    if (error_.empty()) error_ = where_ + ": " + field + " " + what;
  }

 private:
  const json& entry_;
  std::string where_;
  std::string error_;
};

bool valid_token_word(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

}  // namespace

Result<Catalogue> Catalogue::parse(std::string_view json_text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range ("1e999")
    return Result<Catalogue>::failure(std::string(source) + ": " +
                                      core::json_problem(json_text, e.what()));
  }
  const std::string src(source);
  if (!doc.is_object() || !doc.contains("types") || !doc["types"].is_array()) {
    return Result<Catalogue>::failure(src + ": expected an object with an array \"types\"");
  }
  Catalogue catalogue;
  const json& types = doc["types"];
  for (std::size_t i = 0; i < types.size(); ++i) {
    const json& entry = types[i];
    std::string where = src + ": types[" + std::to_string(i) + "]";
    if (!entry.is_object()) {
      return Result<Catalogue>::failure(where + ": must be an object");
    }
    if (auto t = entry.find("type"); t != entry.end() && t->is_string()) {
      where += " (" + t->get<std::string>() + ")";
    }
    EntryReader r(entry, where);
    PartType type;
    type.name = r.text("type");
    if (!r.failed() && !valid_token_word(type.name)) {
      r.fail("type", "must use only a-z, 0-9 and '-', got \"" + type.name + "\"");
    }
    const std::string function = r.text("function");
    if (!r.failed()) {
      if (auto f = kFunctionWords.parse(function)) {
        type.function = *f;
      } else {
        r.fail("function", "must be \"bolt\", \"misc\" or \"nut\", got \"" + function + "\"");
      }
    }
    type.holes = r.count("holes");
    type.threads = r.count("threads");
    type.thickness = r.length("thickness", true);
    const bool is_bolt = type.function == PartFunction::bolt;
    type.thread_length = r.length("thread_length", is_bolt);
    type.consumes_thread = r.flag("consumes_thread");
    type.head = r.text("head", is_bolt);
    type.colours = r.words("colours", true);
    type.words = r.words("words", false);
    if (!r.failed()) {
      if (is_bolt && type.thread_length <= 0) {
        r.fail("thread_length", "must be > 0 for a bolt");
      } else if (type.function == PartFunction::misc && type.holes == 0) {
        r.fail("holes", "must be > 0 for a misc part (a bolt must pass through it)");
      } else if (type.function == PartFunction::nut && type.threads == 0) {
        r.fail("threads", "must be > 0 for a nut part (a bolt must screw into it)");
      }
    }
    for (const auto& c : type.colours) {
      if (!r.failed() && !valid_token_word(c)) {
        r.fail("colours", "must use only a-z, 0-9 and '-', got \"" + c + "\"");
      }
    }
    if (r.failed()) return Result<Catalogue>::failure(r.error());
    if (catalogue.find_type(type.name) != nullptr) {
      return Result<Catalogue>::failure(where + ": type \"" + type.name + "\" is listed twice");
    }
    catalogue.types_.push_back(std::move(type));
  }
  if (catalogue.types_.empty()) {
    return Result<Catalogue>::failure(src + ": \"types\" is empty");
  }
  for (const auto& t : catalogue.types_) {
    catalogue.colours_.insert(catalogue.colours_.end(), t.colours.begin(), t.colours.end());
  }
  std::sort(catalogue.colours_.begin(), catalogue.colours_.end());
  catalogue.colours_.erase(std::unique(catalogue.colours_.begin(), catalogue.colours_.end()),
                           catalogue.colours_.end());
  // A colour must not be a type name: "red-bar3" has to split one way only.
  for (const auto& c : catalogue.colours_) {
    if (catalogue.find_type(c) != nullptr) {
      return Result<Catalogue>::failure(src + ": colour \"" + c + "\" is also a type name");
    }
  }
  return catalogue;
}

Result<Catalogue> Catalogue::load_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Result<Catalogue>::failure(path.string() + ": cannot open the part catalogue");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

const Catalogue& Catalogue::standard() {
  static const Catalogue catalogue = [] {
    auto loaded = load_file(data_file("parts.json"));
    if (!loaded) {
      std::fprintf(stderr, "werkbank: broken installation: %s\n", loaded.error().message.c_str());
      std::abort();
    }
    return std::move(loaded).value();
  }();
  return catalogue;
}

const PartType* Catalogue::find_type(std::string_view name) const {
  for (const auto& t : types_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

bool Catalogue::is_colour(std::string_view colour) const {
  return std::binary_search(colours_.begin(), colours_.end(), colour);
}

bool Catalogue::offers(std::string_view colour, std::string_view type) const {
  const PartType* t = find_type(type);
  return t != nullptr &&
         std::find(t->colours.begin(), t->colours.end(), colour) != t->colours.end();
}

}  // namespace werkbank::assembly
