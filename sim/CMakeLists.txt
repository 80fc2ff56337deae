# Scene simulator: rendered table/person camera sequences with ground truth.
werkbank_module(sim PUBLIC werkbank::assembly werkbank::core opencv_core opencv_imgproc
                    PRIVATE opencv_imgcodecs
                            nlohmann_json::nlohmann_json)
