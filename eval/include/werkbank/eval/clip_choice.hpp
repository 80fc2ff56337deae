#pragma once
// Which Something-Else clips `werkbank eval hands` evaluates: a set of them, or clips by
// name, from the folder given or the shared data's.
//
//   auto choice = choose_hand_clips("", ClipSet::test, {});
//   evaluate_hands(choice->clips, options);   // choice->set == "test"

#include <string>
#include <vector>

#include "werkbank/eval/hand_evaluation.hpp"

namespace werkbank::eval {

struct ClipChoice {
  std::vector<HandClip> clips;
  std::string set;  // the set's name, or the clips' names separated by spaces
};

// The clips of `data` ("" = shared_data_directory()/person/something-else): those named in
// `names`, in their order, or without names the clips of `set`. An error names a clip that
// is not there ("no clip NAME in DIR") or what load_something_else found wrong.
Result<ClipChoice> choose_hand_clips(const std::string& data, ClipSet set,
                                     const std::vector<std::string>& names);

}  // namespace werkbank::eval
