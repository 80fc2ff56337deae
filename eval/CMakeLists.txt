# Evaluations, baselines in the same run, the tables of docs/results.md. A recogniser never
# knows it is being evaluated: generators (sim/) and recognisers (perception/) meet here, or in
# scenarios/ where the Workbench and the web's session share the same generated worlds.
werkbank_module(eval
  PUBLIC werkbank::speech werkbank::scenarios werkbank::pipeline werkbank::perception
         werkbank::sim werkbank::reasoning werkbank::assembly werkbank::core
  PRIVATE nlohmann_json::nlohmann_json)
