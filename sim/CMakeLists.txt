# Scene simulator: rendered table/person camera sequences with ground truth, and the
# generated symbolic sessions (session_generator.hpp), which speak reasoning's types.
werkbank_module(sim PUBLIC werkbank::reasoning werkbank::assembly opencv_core opencv_imgproc
                    PRIVATE nlohmann_json::nlohmann_json)
