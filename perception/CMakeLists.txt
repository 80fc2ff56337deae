# Pixels and trajectories, one room per thesis chapter (src/ and include/werkbank/perception/):
#   video/       frame sources: video files, cameras, image folders
#   skin/        adaptive skin-colour segmentation (Ch. 4)
#   tracking/    Kalman tracking of skin regions and hand selection (Ch. 5.2)
#   activities/  Condensation trajectory recognition, Put/Screw post-processing (Ch. 5.3)
#   actions/     the integrated recogniser with symbolic context, domains (Ch. 6)
#   objects/     baufix object recognition on table images (§2.2, §7.3; an OpenCV ml forest)
werkbank_module(perception
  PUBLIC werkbank::reasoning werkbank::core opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs opencv_videoio opencv_objdetect opencv_ml Eigen3::Eigen
          nlohmann_json::nlohmann_json)
