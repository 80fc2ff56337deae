# Scenarios: where sim/'s generators are run through the recognisers and the Workbench — the
# generated session as a source (`werkbank run --generate`), the simulated session of
# `werkbank serve --sim` and `werkbank run --sim` (both cameras, and the table picture of the
# page), the generated regions stream of `werkbank track --generate`. The only room that sees
# both sim and the Workbench: pipeline/ and web/ never link sim.
werkbank_module(scenarios
  PUBLIC werkbank::pipeline werkbank::perception werkbank::sim werkbank::reasoning
         werkbank::assembly werkbank::core opencv_core)
