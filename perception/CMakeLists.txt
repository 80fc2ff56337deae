# Pixels and trajectories: skin colour, tracking, Condensation, Put/Screw.
werkbank_module(perception
  PUBLIC werkbank::reasoning werkbank::core opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs opencv_videoio opencv_objdetect Eigen3::Eigen
          nlohmann_json::nlohmann_json)
