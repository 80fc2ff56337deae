# Scene simulator: rendered table/person camera sequences with ground truth.
werkbank_module(sim PUBLIC werkbank::assembly opencv_core opencv_imgproc
                    PRIVATE nlohmann_json::nlohmann_json)
