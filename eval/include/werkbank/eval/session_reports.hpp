#pragma once
// `werkbank eval session` end to end: the activity models trained into a temporary file when
// none are given, the sessions evaluated once per table recognition asked for, and the
// report — or, with several recognitions, their comparison — as text or JSON.
//
//   SessionEvaluationOptions o;  o.sessions = 10;
//   auto text = session_reports(o, {TableRecognition::whole}, false, {});
//   std::cout << *text;                     // format_session_report

#include <functional>
#include <string>
#include <vector>

#include "werkbank/eval/session_evaluation.hpp"

namespace werkbank::eval {

// Evaluates the sessions of `options` once per recognition of `recognitions` (told to `note`,
// "table recognition whole:", when there are several). Without options.gesture_models the
// construction models are trained first on generated persons 1-5 (as `werkbank gestures
// train --generated`, told to `note`) into a temporary file, removed at the end.
Result<std::string> session_reports(SessionEvaluationOptions options,
                                    const std::vector<pipeline::TableRecognition>& recognitions,
                                    bool json, const std::function<void(const std::string&)>& note);

}  // namespace werkbank::eval
