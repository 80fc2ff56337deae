# The Workbench: sources, the stages in the order of the data flow (DESIGN.md), the one
# scene state, snapshots and subscriptions for the dialog, reports and the web view.
# Video sources read files and cameras (imgcodecs, videoio); only pipeline/src/sources.cpp
# uses them.
werkbank_module(pipeline
  PUBLIC werkbank::dialog werkbank::db werkbank::perception werkbank::sim werkbank::reasoning
         werkbank::assembly werkbank::core opencv_core
  PRIVATE opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)
