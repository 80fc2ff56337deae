# Speech in and out for the dialog (thesis p. 120: speech recognition -> understanding ->
# dialog): the grammar generated from the dialog's lexicon, recognition with PocketSphinx,
# synthesis of replies with eSpeak NG, audio files and noise. The engines are optional: without
# the Debian packages (or with -DWERKBANK_SPEECH=OFF) the module builds with speech/engines/
# unavailable.cpp, whose factories return an error that says what to install.
werkbank_module(speech PUBLIC werkbank::dialog werkbank::core PRIVATE nlohmann_json::nlohmann_json)

set(WERKBANK_SPEECH_ENGINES OFF)
set(WERKBANK_SPEECH_MODEL_DIR "")
if(WERKBANK_SPEECH)
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    # Not IMPORTED_TARGET: Debian's pocketsphinx.pc names /usr/include/sphinxbase, which does
    # not exist (sphinxbase's headers are under the multiarch folder), and CMake refuses it.
    pkg_check_modules(POCKETSPHINX QUIET pocketsphinx sphinxbase)
    pkg_check_modules(ESPEAK_NG QUIET IMPORTED_TARGET espeak-ng)
    if(POCKETSPHINX_FOUND)
      pkg_get_variable(WERKBANK_SPEECH_MODEL_DIR pocketsphinx modeldir)
    endif()
  endif()
  if(POCKETSPHINX_FOUND AND ESPEAK_NG_FOUND AND EXISTS "${WERKBANK_SPEECH_MODEL_DIR}/en-us/en-us")
    set(WERKBANK_SPEECH_ENGINES ON)
  else()
    message(STATUS "werkbank speech: OFF - PocketSphinx with its US English model and eSpeak NG "
                   "were not all found; `werkbank dialog --speech-in/--speech-out` will say so. "
                   "To have speech: apt-get install libpocketsphinx-dev libsphinxbase-dev "
                   "pocketsphinx-en-us libespeak-ng-dev (scripts/install-deps.sh), then configure again.")
  endif()
else()
  message(STATUS "werkbank speech: OFF (-DWERKBANK_SPEECH=OFF)")
endif()

if(WERKBANK_SPEECH_ENGINES)
  message(STATUS "werkbank speech: ON (PocketSphinx ${POCKETSPHINX_pocketsphinx_VERSION}, eSpeak NG "
                 "${ESPEAK_NG_VERSION}, model ${WERKBANK_SPEECH_MODEL_DIR}/en-us)")
  target_sources(werkbank_speech PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engines/pocketsphinx_recogniser.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/engines/espeak_synthesiser.cpp)
  set(pocketsphinx_includes "")
  foreach(dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
    if(EXISTS "${dir}")
      list(APPEND pocketsphinx_includes "${dir}")
    endif()
  endforeach()
  add_library(PocketSphinx::PocketSphinx INTERFACE IMPORTED)
  target_include_directories(PocketSphinx::PocketSphinx INTERFACE ${pocketsphinx_includes})
  target_link_directories(PocketSphinx::PocketSphinx INTERFACE ${POCKETSPHINX_LIBRARY_DIRS})
  target_link_libraries(PocketSphinx::PocketSphinx INTERFACE ${POCKETSPHINX_LIBRARIES})
  target_link_libraries(werkbank_speech PRIVATE PocketSphinx::PocketSphinx PkgConfig::ESPEAK_NG)
  target_compile_definitions(werkbank_speech PRIVATE
    WERKBANK_SPEECH_MODEL_DIR="${WERKBANK_SPEECH_MODEL_DIR}/en-us")
  # PocketSphinx's and sphinxbase's headers are C with old-style declarations.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/engines/pocketsphinx_recogniser.cpp
                              PROPERTIES COMPILE_OPTIONS "-Wno-pedantic;-Wno-unused-parameter")
else()
  target_sources(werkbank_speech PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engines/unavailable.cpp)
endif()
set(WERKBANK_SPEECH_ENGINES ${WERKBANK_SPEECH_ENGINES} PARENT_SCOPE)
