# Scene simulator: rendered table/person camera sequences with ground truth, and the
# generated symbolic sessions (session_generator.hpp), which speak reasoning's types.
werkbank_module(sim PUBLIC werkbank::reasoning werkbank::assembly werkbank::core
                           opencv_core opencv_imgproc
                    PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json)
