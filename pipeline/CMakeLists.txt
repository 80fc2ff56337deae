# The Workbench: sources, the stages in the order of the data flow (DESIGN.md), the one
# scene state, snapshots and subscriptions for the dialog, reports and the web view.
# Video sources are perception's (perception/frame_source.hpp links imgcodecs and videoio);
# pipeline/ itself reads no files through OpenCV.
werkbank_module(pipeline
  PUBLIC werkbank::dialog werkbank::db werkbank::perception werkbank::sim werkbank::reasoning
         werkbank::assembly werkbank::core opencv_core
  PRIVATE nlohmann_json::nlohmann_json)
