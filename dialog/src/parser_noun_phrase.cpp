// The utterance parser's noun phrases (parser.hpp): "the second red bolt from the left",
// "the bar in my left hand", "the cube closest to the yellow bolt", "both of them".
#include <memory>

#include "parser.hpp"

namespace werkbank::dialog {

std::optional<NounPhrase> UtteranceParser::noun_phrase(int depth) {
  if (depth > 6 || at_end()) return std::nullopt;
  const std::size_t start = pos_;
  NounPhrase np;
  if (!pronoun_phrase(np)) {
    determiner();
    if (!modifiers_and_head(np)) {
      pos_ = start;
      return std::nullopt;
    }
    while (!at_end() && post_modifier(np, depth)) {
    }
  }
  np.text = text_of(start, pos_);
  return np;
}

// A noun phrase that is a pronoun or stands for one: "both of them", "it", "this (one)",
// "what I am holding (in my left hand)".
bool UtteranceParser::pronoun_phrase(NounPhrase& np) {
  if (accept("np.both")) {
    accept("np.both_after");
    np.pronoun = Pronoun::both;
    np.plural = true;
    return true;
  }
  if (accept("np.them_both")) {
    np.pronoun = Pronoun::both;
    np.plural = true;
    return true;
  }
  if (accept("np.it")) {
    np.pronoun = Pronoun::it;
    return true;
  }
  if (accept("np.what_i_hold")) {
    np.held = true;
    if (accept("hand.in")) np.hand = accept_hand_phrase();
    return true;
  }
  // "this", "that one"; but "that bolt" is a demonstrative determiner (determiner()).
  if (is(0, "np.demonstrative") && (is(1, "np.one") || !starts_modifier(1))) {
    ++pos_;
    accept("np.one");
    np.pronoun = Pronoun::this_one;
    return true;
  }
  return false;
}

void UtteranceParser::determiner() {
  if (is(0, "np.demonstrative"))
    ++pos_;
  else
    accept("np.determiner");
}

// "other", the modifiers and the head noun (or a known name); false when there was none of
// them.
bool UtteranceParser::modifiers_and_head(NounPhrase& np) {
  bool modified = false;
  if (accept("np.other")) {
    np.pronoun = Pronoun::other;
    modified = true;
  }
  while (!at_end()) {
    if (head_noun(np)) return true;
    if (!modifier(np)) break;
    modified = true;
  }
  return modified;
}

bool UtteranceParser::head_noun(NounPhrase& np) {
  if (auto name = name_at(pos_)) {
    np.name = name->second;
    pos_ += name->first;
    return true;
  }
  auto noun = lexicon_.noun(words_, pos_);
  if (!noun) return false;
  for (std::size_t k = 0; k < noun->length; ++k)
    if (plural_[pos_ + k]) np.plural = true;
  for (std::size_t k = 0; k < noun->length; ++k)
    np.noun += (k ? (hyphen_[pos_ + k - 1] ? "-" : " ") : "") + words_[pos_ + k];
  pos_ += noun->length;
  if (noun->meaning == "assembly") {
    np.assembly_only = true;
  } else if (noun->meaning == "part") {
    np.part_only = true;
  } else if (noun->meaning != "one") {
    np.types = lexicon_.types_of(noun->meaning);
    np.part_only = true;
  }
  return true;
}

// One modifier before the head noun: a colour, "three hole", a size, an ordinal, a bolt
// head, a place among the candidates.
bool UtteranceParser::modifier(NounPhrase& np) {
  if (auto colour = lexicon_.colour(words_, pos_)) {
    np.colour = colour->meaning;
    pos_ += colour->length;
    return true;
  }
  if (auto n = lexicon_.number(peek()); n && is(1, "np.hole")) {
    np.holes = *n;
    pos_ += 2;
    return true;
  }
  if (auto size = size_at(0)) {
    np.size = *size;
    ++pos_;
    return true;
  }
  if (int n = lexicon_.ordinal(peek())) {
    np.ordinal = n;
    ++pos_;
    return true;
  }
  if (accept("np.head.round")) {
    np.head = "round";
    return true;
  }
  if (accept("np.head.hexagon")) {
    np.head = "hexagon";
    return true;
  }
  return extreme_modifier(np);
}

// leftmost / left, rightmost / right, nearest (to me), middle, farthest / back.
bool UtteranceParser::extreme_modifier(NounPhrase& np) {
  if (accept("np.leftmost") || (!is(1, "np.no_extreme_before") && accept("side.left"))) {
    np.extreme = Extreme::leftmost;
    return true;
  }
  if (accept("np.rightmost") || (!is(1, "np.no_extreme_before") && accept("side.right"))) {
    np.extreme = Extreme::rightmost;
    return true;
  }
  // "nearest to me" is the extreme, "nearest to the bolt" a relation (post_modifier).
  const bool nearest = is(1, "np.to") ? is(1, "np.to_me") && accept("np.nearest")
                                      : accept("np.nearest") || accept("side.front");
  if (nearest) {
    np.extreme = Extreme::nearest;
    accept("np.to_me");
    return true;
  }
  if (accept("np.middle")) {
    np.extreme = Extreme::middle;
    return true;
  }
  if (accept("np.farthest")) {
    np.extreme = Extreme::farthest;
    return true;
  }
  return false;
}

// long / short (length), big / small (the whole part), in any degree.
std::optional<Size> UtteranceParser::size_at(std::size_t k) const {
  if (is(k, "size.longest")) return Size::longest;
  if (is(k, "size.shortest")) return Size::shortest;
  if (is(k, "size.biggest")) return Size::biggest;
  if (is(k, "size.smallest")) return Size::smallest;
  return std::nullopt;
}

bool UtteranceParser::starts_modifier(std::size_t k) const {
  const auto& w = peek(k);
  if (w.empty()) return false;
  if (lexicon_.noun(words_, pos_ + k) || lexicon_.colour(words_, pos_ + k) || lexicon_.number(w))
    return true;
  if (size_at(k)) return true;
  return is(k, "np.modifier_word") || name_at(pos_ + k).has_value();
}

// --- post-modifiers ---

bool UtteranceParser::post_modifier(NounPhrase& np, int depth) {
  using StepFunction = Step (UtteranceParser::*)(NounPhrase&, int);
  static constexpr StepFunction steps[] = {
      &UtteranceParser::counted_from_side,   &UtteranceParser::with_clause,
      &UtteranceParser::in_hand_or_front,    &UtteranceParser::on_table,
      &UtteranceParser::nearest_or_farthest, &UtteranceParser::between,
      &UtteranceParser::held_by_me,          &UtteranceParser::side_relation,
      &UtteranceParser::behind_or_next_to};
  for (const auto step : steps) {
    const std::size_t before = pos_;
    const Step found = (this->*step)(np, depth);
    if (found == Step::matched) return true;
    pos_ = before;
    if (found == Step::stop) return false;
  }
  return false;
}

// "the second bolt from the left" (counting from the left when no side is said).
UtteranceParser::Step UtteranceParser::counted_from_side(NounPhrase& np, int) {
  if (np.ordinal == 0 || !accept("np.counted_from")) return Step::no;
  const Extreme side = accept("side.left")    ? Extreme::leftmost
                       : accept("side.right") ? Extreme::rightmost
                       : accept("side.front") ? Extreme::nearest
                       : accept("side.back")  ? Extreme::farthest
                                              : Extreme::none;
  if (side == Extreme::none) return Step::no;
  np.extreme = side;
  return Step::matched;
}

// "with 5 holes", "with a round head".
UtteranceParser::Step UtteranceParser::with_clause(NounPhrase& np, int) {
  if (!accept("np.with")) return Step::no;
  if (auto n = lexicon_.number(peek()); n && is(1, "np.hole")) {
    np.holes = *n;
    pos_ += 2;
    return Step::matched;
  }
  accept("np.with_article");
  if (accept("np.with_head.round")) {
    np.head = "round";
    return Step::matched;
  }
  if (accept("np.with_head.hexagon")) {
    np.head = "hexagon";
    return Step::matched;
  }
  return Step::stop;
}

// "in my left hand", "in my hands", "in front".
UtteranceParser::Step UtteranceParser::in_hand_or_front(NounPhrase& np, int) {
  if (!accept("np.in_from")) return Step::no;
  if (auto h = accept_hand_phrase()) {
    np.hand = h;
    return Step::matched;
  }
  if (accept("np.in_hands")) {
    np.held = true;
    return Step::matched;
  }
  if (accept("side.front") && !is(0, "np.of")) {
    np.extreme = Extreme::nearest;
    return Step::matched;
  }
  return Step::no;
}

UtteranceParser::Step UtteranceParser::on_table(NounPhrase& np, int) {
  if (!accept("np.on_table")) return Step::no;
  np.on_table = true;
  return Step::matched;
}

// "nearest to me"; "the cube closest to the yellow bolt", "the bar farthest from the ring".
UtteranceParser::Step UtteranceParser::nearest_or_farthest(NounPhrase& np, int depth) {
  if (accept("np.nearest_to_me")) {
    np.extreme = Extreme::nearest;
    return Step::matched;
  }
  const bool far = accept("np.farthest_from");
  if (!far && !accept("np.nearest_to")) return Step::no;
  return landmark(np, far ? Relation::farthest_from : Relation::nearest_to, depth, Step::stop);
}

// The landmark of `relation`: the noun phrase that follows; `missing` when there is none.
UtteranceParser::Step UtteranceParser::landmark(NounPhrase& np, Relation relation, int depth,
                                                Step missing) {
  auto landmark = noun_phrase(depth + 1);
  if (!landmark) return missing;
  np.relation = relation;
  np.landmark = std::make_shared<NounPhrase>(std::move(*landmark));
  return Step::matched;
}

// "the bolt between the ring and the yellow cube".
UtteranceParser::Step UtteranceParser::between(NounPhrase& np, int depth) {
  if (!accept("np.between")) return Step::no;
  auto first = noun_phrase(depth + 1);
  if (!first || !accept("np.between_and")) return Step::stop;
  auto second = noun_phrase(depth + 1);
  if (!second) return Step::stop;
  np.relation = Relation::between;
  np.landmark = std::make_shared<NounPhrase>(std::move(*first));
  np.landmark2 = std::make_shared<NounPhrase>(std::move(*second));
  return Step::matched;
}

// "the bolt that I am holding".
UtteranceParser::Step UtteranceParser::held_by_me(NounPhrase& np, int) {
  if (!accept("np.held_by_me")) return Step::no;
  np.held = true;
  return Step::matched;
}

// "left of X", "to the left of X", "on the right side of X", "in front of X"; without a
// landmark a place: "on the left", "in front", "at the back".
UtteranceParser::Step UtteranceParser::side_relation(NounPhrase& np, int depth) {
  const std::size_t r = pos_;
  accept("np.side_lead");
  accept("article.the");
  Relation relation = Relation::none;
  Extreme extreme = Extreme::none;
  if (accept("side.left")) {
    relation = Relation::left_of;
    extreme = Extreme::leftmost;
  } else if (accept("side.right")) {
    relation = Relation::right_of;
    extreme = Extreme::rightmost;
  } else if (pos_ == r && accept("np.in_front")) {
    relation = Relation::in_front_of;
    extreme = Extreme::nearest;
  } else if (accept("side.back") && pos_ - r >= 2) {
    extreme = Extreme::farthest;
  }
  if (relation == Relation::none && extreme == Extreme::none) return Step::no;
  accept("np.side");
  if (relation != Relation::none && accept("np.of")) {
    return landmark(np, relation, depth, Step::no);
  }
  if (pos_ - r < 2 && relation != Relation::in_front_of) return Step::no;
  np.extreme = extreme;  // "on the left", "in front"
  return Step::matched;
}

// "behind X", "next to X", "near X", "by X".
UtteranceParser::Step UtteranceParser::behind_or_next_to(NounPhrase& np, int depth) {
  const bool behind = accept("np.behind");
  if (!behind && !accept("np.next_to")) return Step::no;
  return landmark(np, behind ? Relation::behind : Relation::next_to, depth, Step::no);
}

}  // namespace werkbank::dialog
