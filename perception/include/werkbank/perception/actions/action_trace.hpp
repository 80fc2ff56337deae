#pragma once
// The integrated recogniser's state after one frame, in words a person can follow
// (`werkbank actions recognize --trace`): one JSON object per hand with the hand's GHC
// (empty, holding, unknown), its movement direction and, per child model, its samples, the
// samples bound to an object, their weight share and the model's end probability (Eq. 5.10):
//
//   {"t":2.96,"hand":"right","ghc":"empty","direction":12.0,
//    "children":[{"name":"Reach","n":812,"bound":640,"w":0.31,"end":0.02},…]}

#include <string>
#include <vector>

#include "werkbank/perception/actions/action_recogniser.hpp"

namespace werkbank::perception {

// One line per hand the recogniser has (a one-handed domain, the office: only its hand), left
// first, at time t (rounded to ms).
std::vector<std::string> trace_lines(const ActionRecogniser& recogniser, double t);

}  // namespace werkbank::perception
