// The flags of the Workbench commands (workbench_flags.hpp).
#include "workbench_flags.hpp"

namespace werkbank::app {

void add_workbench_flags(CLI::App* cmd, WorkbenchFlags& flags, const std::string& recorded,
                         bool prints_events) {
  cmd->add_option("--options", flags.options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)")
      ->group("Workbench");
  cmd->add_flag("--unfiltered", flags.unfiltered,
                "No part-memory filtering (N_rec 1, T_skip 0): every flicker is a change")
      ->group("Workbench");
  if (prints_events)
    cmd->add_flag("--changes", flags.changes,
                  "Also print the part memory's scene changes that caused no action")
        ->group("Output");
  cmd->add_option("--db", flags.database,
                  "Store fused placed assemblies and the session's event log in this database "
                  "(a file, or postgresql://USER@HOST:PORT/DBNAME)")
      ->group("Workbench");
  cmd->add_option("--bench", flags.bench,
                  "The workbench's name stored with the session and its events (default: the "
                  "host name)")
      ->group("Workbench");
  cmd->add_option("--record", flags.record, "Record every stream into DIR (" + recorded + ")")
      ->group("Workbench");
}

void add_source_flags(CLI::App* cmd, pipeline::SourceOptions& o) {
  cmd->add_option("--person", o.person,
                  "Person camera: a video, an image folder, a camera index, or (with "
                  "--person-stream) a recorded regions/hands stream, - for stdin")
      ->group("Sources");
  cmd->add_option(
         "--fps", o.fps,
         "Frame rate of --person in Hz (default: a video's own rate, else 25, the thesis's "
         "camera; an image folder taken at 12 Hz needs --fps 12)")
      ->check(CLI::PositiveNumber)
      ->group("Sources");
  cmd->add_option("--person-stream", o.person_stream,
                  "What --person delivers: image (default), regions or hands")
      ->group("Sources");
  cmd->add_option("--table", o.table,
                  "Table camera: a video, an image folder or an image (as `werkbank sim table` "
                  "writes); the objects recognised in each frame are the table stream")
      ->group("Sources");
  cmd->add_option("--table-model", o.table_model,
                  "Object model of the table camera (default data/objects/baufix/model.yml.gz)")
      ->group("Table camera");
  cmd->add_option("--table-recognition", o.table_recognition,
                  "The table camera's recognition: whole (every image whole, default), "
                  "task-based (thesis §6.7: only inside the unified context areas of action "
                  "recognition, --action-models; the whole image without areas) or changed (the "
                  "whole image only when it changed since it was recognised)")
      ->group("Table camera");
  cmd->add_option("--whole-image-every", o.whole_image_every,
                  "Task-based: the whole table image every N images (default 10; 0 = only the "
                  "first and those without areas)")
      ->group("Table camera");
  cmd->add_option("--observations", o.observations,
                  "Observation streams (table camera, text, activities; JSON Lines, - for stdin)")
      ->group("Sources");
  cmd->add_option("--objects", o.objects,
                  "Objects streams for action recognition: the scene near the person in "
                  "person-camera pixels ({\"stream\":\"objects\",…} lines, - for stdin)")
      ->group("Sources");
  cmd->add_option("--action-models", o.action_models,
                  "Trained one-hand trajectory models (`werkbank actions train`): recognise "
                  "Pick(X)/Place(X)/Connect with object context on the hands and objects")
      ->group("Action recognition");
  cmd->add_option("--action-domain", o.action_domain,
                  "Action domain: a name under data/domains/ or an actions.json (default "
                  "construction)")
      ->group("Action recognition");
  cmd->add_flag("--connect-at-once", o.connect_at_once,
                "A recognised Connect (the activity's Put/Screw, or the integrated recogniser's) "
                "joins both hands' contents at once, not at the table camera's next "
                "disappearance (docs/results.md, \"End to end on two cameras\")")
      ->group("Action recognition");
  cmd->add_option("--generate", o.generate, "Add sim/'s generated session of this seed")
      ->group("Sources");
  cmd->add_option("--replay", o.replay,
                  "A recording of `--record DIR`, replayed from the stage --from names")
      ->group("Sources");
  cmd->add_option("--from", o.from,
                  "With --replay: the stream the replay starts from: regions (tracking on), "
                  "hands (activity recognition on) or observations (the symbolic layer on; "
                  "default)")
      ->group("Sources");
  cmd->add_option("--models", o.models,
                  "Trained two-hand gesture models (default: the domain's models file)")
      ->group("Person camera");
  cmd->add_option("--domain", o.domain,
                  "Recognition domain: a name under data/domains/ or a folder (default "
                  "construction), as `werkbank gestures recognise --domain`")
      ->group("Person camera");
  cmd->add_option("--skin-options", o.skin_options,
                  "Skin segmentation options (default data/skin/options.json), as `werkbank "
                  "skin run --options`")
      ->group("Person camera");
  cmd->add_option("--skin-model", o.skin_model,
                  "Skin model the segmentation starts from (default data/skin/global-model.json), "
                  "as `werkbank skin run --init global --model`")
      ->group("Person camera");
}

}  // namespace werkbank::app
