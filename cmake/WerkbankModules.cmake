# werkbank's module rules: one library per module folder, and the allowed direction of
# dependencies (docs/architecture.md draws it), checked at configure time.
#
#   werkbank_module(NAME [PUBLIC libs...] [PRIVATE libs...])
#       Builds werkbank_NAME from NAME/src/*.cpp with public headers in NAME/include.
#   werkbank_project_options(TARGET)
#       C++20, -Wall -Wextra -Wpedantic -Werror, and the sanitizers when WERKBANK_SANITIZE.
#   werkbank_check_dependencies()
#       Walks every module's link closure and stops with FATAL_ERROR on a link the rules
#       below do not allow (an upward arrow, or a forbidden third-party library).

include_guard(GLOBAL)

# Which werkbank modules each module may link: only modules below it in the picture.
set(WERKBANK_ALLOWED_core "")
set(WERKBANK_ALLOWED_assembly core)
set(WERKBANK_ALLOWED_reasoning assembly core)
# Generators may speak the symbolic layer's types (observation streams, ground-truth events);
# they never include perception (generators draw, recognisers look; scenarios/ and eval/ bring
# them together).
set(WERKBANK_ALLOWED_sim reasoning assembly core)
# The integrated recogniser reads reasoning's scene state as context (Ch. 6); never sim.
set(WERKBANK_ALLOWED_perception reasoning assembly core)
set(WERKBANK_ALLOWED_db reasoning assembly core)
set(WERKBANK_ALLOWED_dialog db reasoning assembly core)
# The Workbench runs recognisers, never generators: a generated source is scenarios/'s.
set(WERKBANK_ALLOWED_pipeline dialog db perception reasoning assembly core)
# Where generators are run through the recognisers and the Workbench (generated sources, the
# simulated session of `serve --sim` and `run --sim`, generated regions for the tracker): the
# only room that sees both sim and pipeline.
set(WERKBANK_ALLOWED_scenarios pipeline dialog db perception sim reasoning assembly core)
set(WERKBANK_ALLOWED_eval speech scenarios pipeline dialog db perception sim reasoning assembly core)
# The web view serves a Workbench (pipeline) over HTTP; only it links cpp-httplib. Never sim:
# a simulated session comes from app/ (scenarios' sources and pipeline::TablePainter).
set(WERKBANK_ALLOWED_web pipeline dialog db perception reasoning assembly core)
# Speech in and out for the dialog: it hears the dialog's language and speaks its replies.
set(WERKBANK_ALLOWED_speech dialog db reasoning assembly core)
# The command line's machinery (usage errors, help, help examples), apart from the commands.
set(WERKBANK_ALLOWED_cli core)
set(WERKBANK_ALLOWED_app cli web eval scenarios speech pipeline dialog db perception sim reasoning assembly core)

# Which third-party families each module may link. Families: opencv, sqlite, eigen, boost,
# json, cli11, httplib, pocketsphinx (with sphinxbase), espeak. CONVENTIONS.md: third-party types stay at the edges.
set(WERKBANK_THIRD_PARTY_core "")
set(WERKBANK_THIRD_PARTY_assembly boost json)
set(WERKBANK_THIRD_PARTY_reasoning json)
set(WERKBANK_THIRD_PARTY_sim opencv eigen json)
set(WERKBANK_THIRD_PARTY_perception opencv eigen json)
set(WERKBANK_THIRD_PARTY_db sqlite json)
set(WERKBANK_THIRD_PARTY_dialog json)
set(WERKBANK_THIRD_PARTY_speech pocketsphinx espeak json)
set(WERKBANK_THIRD_PARTY_pipeline opencv json)
set(WERKBANK_THIRD_PARTY_scenarios opencv)
set(WERKBANK_THIRD_PARTY_eval opencv eigen json)
set(WERKBANK_THIRD_PARTY_web httplib opencv json)
set(WERKBANK_THIRD_PARTY_cli cli11)
set(WERKBANK_THIRD_PARTY_app opencv eigen sqlite boost json cli11)

set_property(GLOBAL PROPERTY WERKBANK_MODULES "")

function(werkbank_project_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(NOT WERKBANK_SANITIZE AND NOT WERKBANK_FUZZ)
    # The normal build holds the warnings to errors (the fuzz build, compiled by clang, shows
    # its warnings without stopping on them). With -fsanitize, g++ 12 reports false
    # -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function), so the sanitizer
    # build shows warnings but does not stop on them.
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(WERKBANK_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

function(werkbank_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    # A module that has no code yet: headers only.
    add_library(werkbank_${name} INTERFACE)
    add_library(werkbank::${name} ALIAS werkbank_${name})
    target_include_directories(werkbank_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(werkbank_${name} INTERFACE ${ARG_PUBLIC} ${ARG_PRIVATE})
    set_property(GLOBAL APPEND PROPERTY WERKBANK_MODULES ${name})
    return()
  endif()
  add_library(werkbank_${name} STATIC ${sources})
  add_library(werkbank::${name} ALIAS werkbank_${name})
  target_include_directories(werkbank_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(werkbank_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  werkbank_project_options(werkbank_${name})
  if(WERKBANK_UNITY_LIBRARIES)
    # The sanitizer build compiles each module's sources in batches (a unity build): its
    # cold build is what keeps CI inside its budget. The normal build compiles file by file.
    set_target_properties(werkbank_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  endif()
  set_property(GLOBAL APPEND PROPERTY WERKBANK_MODULES ${name})
endfunction()

# The family of a third-party library name, or "" when it is not one we know.
function(_werkbank_family lib out)
  string(TOLOWER "${lib}" l)
  set(f "")
  if(l MATCHES "opencv")
    set(f opencv)
  elseif(l MATCHES "sqlite")
    set(f sqlite)
  elseif(l MATCHES "eigen")
    set(f eigen)
  elseif(l MATCHES "^boost")
    set(f boost)
  elseif(l MATCHES "nlohmann")
    set(f json)
  elseif(l MATCHES "cli11")
    set(f cli11)
  elseif(l MATCHES "httplib")
    set(f httplib)
  elseif(l MATCHES "sphinx")
    set(f pocketsphinx)
  elseif(l MATCHES "espeak")
    set(f espeak)
  endif()
  set(${out} "${f}" PARENT_SCOPE)
endfunction()

# Every library target links directly, and what third-party wrapper targets bring in.
function(_werkbank_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET ${t})
      continue()
    endif()
    get_target_property(aliased ${t} ALIASED_TARGET)
    if(aliased)
      set(t ${aliased})
    endif()
    set(libs "")
    get_target_property(type ${t} TYPE)
    get_target_property(il ${t} INTERFACE_LINK_LIBRARIES)
    if(il)
      list(APPEND libs ${il})
    endif()
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(ll ${t} LINK_LIBRARIES)
      if(ll)
        list(APPEND libs ${ll})
      endif()
    endif()
    foreach(lib IN LISTS libs)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
      if(lib MATCHES "^\\$<" OR lib MATCHES "^-")
        continue()
      endif()
      if(TARGET ${lib})
        get_target_property(a ${lib} ALIASED_TARGET)
        if(a)
          set(lib ${a})
        endif()
      endif()
      if(NOT lib IN_LIST seen)
        list(APPEND seen ${lib})
        # Another module's own links are checked when that module is; follow only
        # third-party wrappers, so a module is judged by what it links itself.
        if(NOT lib MATCHES "^werkbank_")
          list(APPEND todo ${lib})
        endif()
      endif()
    endforeach()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

function(werkbank_check_dependencies)
  get_property(modules GLOBAL PROPERTY WERKBANK_MODULES)
  set(errors "")
  foreach(m IN LISTS modules app)
    set(target werkbank_${m})
    if(m STREQUAL "app")
      set(target werkbank)
    endif()
    if(NOT TARGET ${target})
      continue()
    endif()
    _werkbank_link_closure(${target} closure)
    foreach(lib IN LISTS closure)
      if(lib MATCHES "^werkbank_(.+)$")
        set(dep ${CMAKE_MATCH_1})
        if(NOT dep IN_LIST WERKBANK_ALLOWED_${m})
          set(allowed_text "no other werkbank module")
          if(WERKBANK_ALLOWED_${m})
            list(JOIN WERKBANK_ALLOWED_${m} ", " allowed_text)
          endif()
          list(APPEND errors "${m} links werkbank_${dep}, but ${m} may use only: ${allowed_text}")
        endif()
      else()
        _werkbank_family("${lib}" family)
        if(family AND NOT family IN_LIST WERKBANK_THIRD_PARTY_${m})
          list(APPEND errors "${m} links ${lib} (${family}), which the rules keep out of ${m}")
        endif()
      endif()
    endforeach()
  endforeach()
  if(errors)
    list(REMOVE_DUPLICATES errors)
    list(JOIN errors "\n  " text)
    message(FATAL_ERROR "werkbank dependency check failed:\n  ${text}")
  endif()
  message(STATUS "werkbank dependency check: ok (${modules})")
endfunction()
