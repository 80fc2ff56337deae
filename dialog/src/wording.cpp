// How the dialog says things: part words, numbers, lists, and the description of a thing
// (dialog_internal.hpp).
#include <cctype>
#include <cmath>
#include <sstream>

#include "dialog_internal.hpp"
#include "werkbank/assembly/catalogue.hpp"

namespace werkbank::dialog {

namespace wording {

std::string type_words(const std::string& type) {
  static const std::map<std::string, std::string> words{{"round-bolt", "round bolt"},
                                                        {"hexagon-bolt", "hexagon bolt"},
                                                        {"bar3", "three-hole bar"},
                                                        {"bar5", "five-hole bar"},
                                                        {"bar7", "seven-hole bar"},
                                                        {"rhomb-nut", "rhomb nut"},
                                                        {"bolt", "bolt"}};
  auto it = words.find(type);
  return it == words.end() ? type : it->second;
}

std::string part_words(const std::string& colour, const std::string& type) {
  const auto* t = assembly::Catalogue::standard().find_type(type);
  const bool one_colour = t && t->colours.size() == 1;
  std::string words = type_words(type);
  if (!colour.empty() && !one_colour) words = colour + " " + words;
  return words;
}

std::string with_article(const std::string& words) {
  if (words.empty()) return words;
  const char c = words.front();
  const bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
  return (vowel ? "an " : "a ") + words;
}

std::string join(const std::vector<std::string>& items, const std::string& last) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " " + last + " " : ", ";
    out += items[i];
  }
  return out;
}

std::string number_word(std::size_t n) {
  static const char* words[] = {"no",  "one",   "two",   "three", "four", "five",
                                "six", "seven", "eight", "nine",  "ten"};
  return n <= 10 ? words[n] : std::to_string(n);
}

std::string plural_of(const std::string& noun) {
  if (noun.empty()) return "things";
  if (noun.size() > 1 && noun.back() == 'y') return noun.substr(0, noun.size() - 1) + "ies";
  if (noun.back() == 's') return noun;
  return noun + "s";
}

std::string capitalise(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string hand_text(Hand h) { return "your " + std::string(to_string(h)) + " hand"; }

std::string coordinates(double x, double y) {
  std::ostringstream out;
  out << "(" << std::lround(x) << ", " << std::lround(y) << ")";
  return out.str();
}

std::string plain_notation(const Assembly& a) {
  auto plain = assembly::relabel(a, [](const assembly::Part& p) {
    assembly::Part q = p;
    q.id.clear();
    return q;
  });
  return plain ? plain->notation() : a.notation();
}

std::string np_words(const NounPhrase& np) {
  std::string text = np.text;
  for (const char* article : {"the ", "a ", "an ", "The ", "A ", "An "})
    if (text.rfind(article, 0) == 0) text = text.substr(std::string(article).size());
  return text.empty() ? "such thing" : from_system_side(text);
}

std::string from_system_side(const std::string& text) {
  static const std::map<std::string, std::string> swaps{{"my", "your"},    {"i", "you"},
                                                        {"me", "you"},     {"am", "are"},
                                                        {"mine", "yours"}, {"myself", "yourself"}};
  std::string out, word;
  auto flush = [&] {
    if (word.empty()) return;
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    auto it = swaps.find(lower);
    if (it == swaps.end()) {
      out += word;
    } else {
      std::string swapped = it->second;
      if (std::isupper(static_cast<unsigned char>(word[0])) && lower != "i" && out.empty())
        swapped = capitalise(swapped);
      out += swapped;
    }
    word.clear();
  };
  for (char c : text) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      word += c;
    } else {
      flush();
      out += c;
    }
  }
  flush();
  return out;
}

std::string ago(double seconds) {
  if (seconds < 1.5) return "just now";
  auto unit = [](long n, const char* one) {
    return std::to_string(n) + " " + one + (n == 1 ? "" : "s") + " ago";
  };
  if (seconds < 90) return unit(std::lround(seconds), "second");
  if (seconds < 90 * 60) return unit(std::lround(seconds / 60), "minute");
  if (seconds < 36 * 3600) return unit(std::lround(seconds / 3600), "hour");
  return unit(std::lround(seconds / 86400), "day");
}

}  // namespace wording

using namespace wording;

std::string Dialog::Impl::describe(const Thing& t, bool with_place) const {
  std::string words;
  if (const auto* p = t.part()) {
    words = "the " + part_words(p->colour, p->type);
  } else if (auto name = name_of(t)) {
    words = "the " + *name;
  } else if (t.structure) {
    words = std::string(t.structure->is_complete() ? "the assembly " : "the partial assembly ") +
            plain_notation(*t.structure);
  } else {
    words = "the " + t.notation;
  }
  if (with_place) {
    if (t.hand)
      words += " in your " + std::string(to_string(*t.hand)) + " hand";
    else
      words += " on the table at " + coordinates(t.x, t.y);
  }
  return words;
}

}  // namespace werkbank::dialog
