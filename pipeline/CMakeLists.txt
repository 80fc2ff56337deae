# The Workbench: sources, the stages in the order of the data flow, the one scene state,
# snapshots and subscriptions for the dialog, reports and the web view. It never links sim:
# generated sources are scenarios/'s.
# Video sources are perception's (perception/frame_source.hpp links imgcodecs and videoio);
# pipeline/ itself reads no files through OpenCV.
werkbank_module(pipeline
  PUBLIC werkbank::dialog werkbank::db werkbank::perception werkbank::reasoning
         werkbank::assembly werkbank::core opencv_core
  PRIVATE nlohmann_json::nlohmann_json)
