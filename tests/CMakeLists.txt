# One GoogleTest binary per module: tests/<module>/*.cpp -> werkbank_<module>_tests.
# Every test is labelled "unit:MODULE" (`ctest -L unit`, `ctest -L dialog`); the sanitizer build runs the modules'
# own tests (not the app's and eval's, which run the real binary and whole evaluations and
# stay in the normal build), see scripts/test.sh.
set(WERKBANK_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${WERKBANK_TEST_TMPDIR})
function(werkbank_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(werkbank_${module}_tests ${sources})
  if(module STREQUAL "app")
    # The app's tests run the werkbank binary itself.
    add_dependencies(werkbank_app_tests werkbank)
  else()
    if(module STREQUAL "db" AND NOT WERKBANK_SANITIZE)
      # The database command tests run the werkbank binary too. The sanitizer build makes
      # only the modules' test binaries, not the app, and skips these tests
      # (scripts/test.sh): they run in the normal build, where this dependency holds.
      add_dependencies(werkbank_db_tests werkbank)
    endif()
    target_link_libraries(werkbank_${module}_tests PRIVATE werkbank::${module})
  endif()
  target_link_libraries(werkbank_${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(werkbank_${module}_tests PRIVATE
    WERKBANK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    WERKBANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WERKBANK_BINARY="$<TARGET_FILE:werkbank>")
  werkbank_project_options(werkbank_${module}_tests)
  # The test code itself needs no -O3 (the libraries it tests keep the build's level); -O1
  # keeps the cold build of CI inside its budget.
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(werkbank_${module}_tests PRIVATE -O1)
  endif()
  set(lock "")
  if(module STREQUAL "db")
    # The PostgreSQL cases share one server, and one of them restarts it: the db tests run
    # one at a time (they take seconds), beside the other modules' tests.
    set(lock RESOURCE_LOCK werkbank_postgres)
  endif()
  # One label "unit:MODULE" (`ctest -L unit`, `ctest -L dialog`): a list "unit;MODULE" reaches
  # the discovered tests split, as "unit" only. Each build has its own TEST_TMPDIR (testing::TempDir()), so two
  # checkouts running their tests at once never share a scratch folder.
  gtest_discover_tests(werkbank_${module}_tests
    PROPERTIES ${lock} LABELS "unit:${module}"
               ENVIRONMENT "TEST_TMPDIR=${WERKBANK_TEST_TMPDIR}/"
    DISCOVERY_TIMEOUT 60)
endfunction()

werkbank_module_tests(assembly nlohmann_json::nlohmann_json)
werkbank_module_tests(reasoning nlohmann_json::nlohmann_json)
werkbank_module_tests(core)
# The perception tests feed the recognisers with sim/'s generated persons (tests may bring
# generators and recognisers together; the modules may not).
werkbank_module_tests(perception werkbank::sim nlohmann_json::nlohmann_json ${OpenCV_LIBS})
werkbank_module_tests(db nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::LIBPQ)
# The dialog's sessions run on the Workbench's scene (pipeline::Conversation), as
# `werkbank dialog` does.
werkbank_module_tests(dialog werkbank::pipeline nlohmann_json::nlohmann_json)
werkbank_module_tests(sim nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# The pipeline tests render their inputs with sim/ (the module itself never links it).
werkbank_module_tests(pipeline werkbank::sim nlohmann_json::nlohmann_json)
werkbank_module_tests(scenarios nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# The speech tests speak the dialog's utterances to the recogniser and compare the dialog's
# acts (pipeline::Conversation); the engine tests skip when speech was built without engines.
werkbank_module_tests(speech werkbank::pipeline nlohmann_json::nlohmann_json)
werkbank_module_tests(eval nlohmann_json::nlohmann_json ${OpenCV_LIBS})
werkbank_module_tests(cli)
# The app's tests also run a Workbench by hand, to compare it with the command that
# configures it (`werkbank dialog`).
werkbank_module_tests(app werkbank::pipeline nlohmann_json::nlohmann_json)
# The web view's API tests talk to a real server with httplib's client and raw sockets.
werkbank_module_tests(web PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
# The page in headless Chromium against `werkbank serve --sim` (Debian's chromium,
# chromium-driver and python3-selenium, which the system's python3 has): exit code 77 =
# skipped when they are absent. Not "unit": it runs the real binary (the normal build only).
find_program(WERKBANK_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(WERKBANK_SYSTEM_PYTHON)
  add_test(NAME web.browser
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser_test.py
                   --werkbank $<TARGET_FILE:werkbank>
                   --screenshot ${CMAKE_BINARY_DIR}/web-view.png)
  set_tests_properties(web.browser PROPERTIES LABELS "web;browser" SKIP_RETURN_CODE 77
                                              TIMEOUT 90)
  # `werkbank report`'s page of a recorded run (tests/web/report_browser_test.py), the same
  # browser setup; its screenshot is docs/report.png's command (README, "Reports").
  add_test(NAME web.report_browser
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/web/report_browser_test.py
                   --werkbank $<TARGET_FILE:werkbank>
                   --work ${CMAKE_BINARY_DIR}/report-browser
                   --screenshot ${CMAKE_BINARY_DIR}/report.png)
  set_tests_properties(web.report_browser PROPERTIES LABELS "web;browser" SKIP_RETURN_CODE 77
                                                     TIMEOUT 120)
  # `werkbank serve --camera browser` with Chromium's fake camera playing a shared real clip
  # (tests/web/camera_browser_test.py; the MJPEG file is made in the test's folder): skipped
  # without the browser or ../shared/data.
  add_test(NAME web.camera_browser
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/web/camera_browser_test.py
                   --werkbank $<TARGET_FILE:werkbank>
                   --work ${CMAKE_BINARY_DIR}/camera-browser)
  set_tests_properties(web.camera_browser PROPERTIES LABELS "web;browser" SKIP_RETURN_CODE 77
                                                     TIMEOUT 180)
endif()
# The documents' `sh` examples run against the build's werkbank and compared with the output
# recorded in tests/examples/golden/ (tests/examples/README.md); the runner's own light test.
if(WERKBANK_SYSTEM_PYTHON)
  add_test(NAME examples.documents
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_examples.py
                   --binary $<TARGET_FILE:werkbank> --docs-root ${PROJECT_SOURCE_DIR})
  add_test(NAME examples.runner
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/examples/runner_test.py)
  # Every relative link and repository path the documents name exists.
  add_test(NAME examples.document_links
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-doc-links.py)
  # docs/tutorial.md's commands verbatim: their goldens, and the output the tutorial shows
  # after each of them is what it prints (tests/examples/tutorial_test.py).
  add_test(NAME examples.tutorial
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/examples/tutorial_test.py
                   --binary $<TARGET_FILE:werkbank> --docs-root ${PROJECT_SOURCE_DIR})
  # scripts/sum-session-reports.py, which sums the per-seed session reports of docs/results.md.
  add_test(NAME scripts.sum_session_reports
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/sum_session_reports_test.py
                   --werkbank $<TARGET_FILE:werkbank>)
  set_tests_properties(scripts.sum_session_reports PROPERTIES LABELS app TIMEOUT 120)
  # The long suite (`ctest -L long`; scripts/test.sh leaves it out): claims of docs/results.md
  # whose runs take a minute or more, pinned at the reported value minus a stated margin.
  add_test(NAME long.rendered_scenes
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/long/rendered_scenes_test.py
                   --werkbank $<TARGET_FILE:werkbank>)
  set_tests_properties(long.rendered_scenes PROPERTIES LABELS long TIMEOUT 900)
  add_test(NAME long.action_tables
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/long/action_tables_test.py
                   --werkbank $<TARGET_FILE:werkbank>)
  set_tests_properties(long.action_tables PROPERTIES LABELS long TIMEOUT 1200)
  add_test(NAME long.lego
           COMMAND ${WERKBANK_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/long/lego_test.py
                   --werkbank $<TARGET_FILE:werkbank>)
  set_tests_properties(long.lego PROPERTIES LABELS long TIMEOUT 7200)
  set_tests_properties(examples.documents examples.runner examples.document_links
                       examples.tutorial PROPERTIES LABELS app)
  set_tests_properties(examples.tutorial PROPERTIES TIMEOUT 600)
  set_tests_properties(examples.documents PROPERTIES TIMEOUT 900)
endif()
# The fuzz targets' seeds and regressions, one test per parser (tests/fuzz/README.md).
add_subdirectory(fuzz)

# The module rules (cmake/WerkbankModules.cmake) are enforced at configure time; these
# configure a small project with a forbidden link and expect the check to stop it.
foreach(case upward perception_to_sim sim_to_perception pipeline_to_sim web_to_sim
             core_to_assembly opencv_in_assembly sqlite_in_assembly opencv_in_reasoning allowed)
  add_test(NAME dependency_check.${case}
           COMMAND ${CMAKE_COMMAND}
             -DCASE=${case}
             -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/dependency_check
             -DMODULES=${PROJECT_SOURCE_DIR}/cmake
             -DWORK=${CMAKE_CURRENT_BINARY_DIR}/dependency_check/${case}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_check/run_case.cmake)
  set_tests_properties(dependency_check.${case} PROPERTIES LABELS unit)
endforeach()
