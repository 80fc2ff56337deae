# The web view (`werkbank serve`): a live Workbench behind an HTTP server (cpp-httplib, only
# here), the JSON API, Server-Sent Events, and the SVG pictures of assemblies. The page's
# static files are in data/web/. It never links sim: a simulated session's sources and its
# table picture (pipeline::TablePainter) are scenarios/'s, handed over by app/.
werkbank_module(web
  PUBLIC werkbank::pipeline werkbank::perception werkbank::dialog werkbank::db werkbank::assembly
         werkbank::core
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json opencv_imgcodecs Threads::Threads)
