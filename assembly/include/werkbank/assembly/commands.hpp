#pragma once
// The texts of `werkbank assembly …`, one function per subcommand: each takes the command's
// input and returns what it prints, or the error whose message it prints on stderr.
//
//   std::cout << *liaison_text("(bolt bar3 cube)", false);   // "bolt#1 - bar3#1 - cube#1\n"
//   std::cout << *same_text("(bolt bar3 cube)", "bolt - bar3 - cube");  // "same\n"

#include <string>

#include "werkbank/assembly/recognition.hpp"

namespace werkbank::assembly {

// `assembly liaison|canon TEXT`: the (canonical) liaison lines, one per line.
Result<std::string> liaison_text(const std::string& text, bool canonical);
// `assembly same A B`: "same" or "different"; errors name "A: " or "B: ".
Result<std::string> same_text(const std::string& a, const std::string& b);
// `assembly describe TEXT`: every structural description, one notation per line.
Result<std::string> descriptions_text(const std::string& text);
// `assembly plan TEXT`: the printed two-hand construction plan.
Result<std::string> plan_text(const std::string& text);
// `assembly fuse`: the fused liaison lines of the two files, after the fusion steps as "# "
// lines when `explain`; "the process file: …" when one cannot be read.
Result<std::string> fusion_text(const std::string& visual_file, const std::string& process_file,
                                bool explain);
// `assembly recognise --layout NOTATION`: the cluster JSON laid out from the assembly.
Result<std::string> layout_text(const std::string& notation, const RecognitionOptions& options);
// `assembly recognise CLUSTER`: the recognition report of the cluster JSON read from `file`.
Result<std::string> recognition_text(const std::string& file, const RecognitionOptions& options);

}  // namespace werkbank::assembly
