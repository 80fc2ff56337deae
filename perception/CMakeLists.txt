# Pixels and trajectories: skin colour, tracking, Condensation, Put/Screw, table objects
# (the region classifier is an OpenCV ml random forest, kept inside object_recogniser.cpp).
werkbank_module(perception
  PUBLIC werkbank::reasoning werkbank::core opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs opencv_videoio opencv_objdetect opencv_ml Eigen3::Eigen
          nlohmann_json::nlohmann_json)
