# Evaluations, baselines in the same run, the tables of the README. A recogniser never
# knows it is being evaluated: generators (sim/) and recognisers (perception/) meet here.
werkbank_module(eval
  PUBLIC werkbank::speech werkbank::pipeline werkbank::perception werkbank::sim werkbank::reasoning
         werkbank::assembly werkbank::core
  PRIVATE nlohmann_json::nlohmann_json)
