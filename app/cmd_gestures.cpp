// `werkbank gestures import|train|eval|recognise` and `werkbank eval activities`: trajectory
// recognition with the Condensation recogniser (thesis Ch. 5.3-5.4) and the $1 and 1-NN
// baselines.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/gesture_runs.hpp"
#include "werkbank/eval/person_camera_demos.hpp"
#include "werkbank/pipeline/person_camera_runs.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::eval;

// `werkbank eval …`'s subcommands of this chapter.
void setup_eval_activities(CLI::App& root, Invocation& invocation) {
  auto* act = eval_group(root)->add_subcommand(
      "activities", "Table 5.1 on generated persons: child/parent models and Put/Screw");
  auto ao = std::make_shared<ActivityTableRun>();
  act->add_option("--persons", ao->table.evaluation.persons, "Test persons (not in training)");
  act->add_option("--sequences", ao->table.evaluation.sequences_per_person, "Sequences per person");
  act->add_option("--seed", ao->table.evaluation.seed,
                  "Seed of the test persons and their sequences (default 2; docs/results.md's "
                  "validation set is --first-person 301 --seed 77)");
  act->add_option("--first-person", ao->table.evaluation.first_person,
                  "Id of the first test person (default 101)");
  act->add_flag("!--no-outside", ao->table.outside,
                "Skip the persons outside the training range (ids from 501)");
  act->add_flag("--via-points", ao->table.evaluation.via_points,
                "Test persons move by via-points with overshoot and tremor (issue 28)");
  act->add_flag("--train-via-points", ao->table.train.via_points, "Training persons too");
  act->add_option("--train-persons", ao->table.train.persons, "Training persons");
  act->add_option("--train-sequences", ao->table.train.sequences_per_person,
                  "Sequences per training person");
  act->add_option("--samples", ao->table.samples, "Override N");
  act->add_option("--spec", ao->spec, "Model spec (default: the domain's models file)");
  act->add_option("--domain", ao->domain,
                  "Domain name (data/domains/NAME) or folder/file (default construction)");
  on_run(act, invocation, [ao] {
    return failed(write_activity_table(*ao, std::cout), "werkbank eval activities: ") ? 1 : 0;
  });
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* g =
      root.add_subcommand("gestures", "Trajectory recognition: import, train, eval, recognise");
  g->require_subcommand(1);

  auto* imp = g->add_subcommand("import", "Convert a shared trajectory set to werkbank's file");
  auto ia = std::make_shared<GestureImport>();
  imp->add_option("SET", ia->set, "dollar1 or midair")->required();
  imp->add_option("DIR", ia->dir, "The set's folder")->required();
  imp->add_option("--out", ia->out, "Output file (default: standard output)");
  on_run(imp, invocation, [ia] {
    return failed(import_gestures(*ia, std::cout, std::cerr), "werkbank gestures import: ") ? 1 : 0;
  });

  auto* tr = g->add_subcommand("train", "Train child models from labelled, segmented examples");
  auto ta = std::make_shared<GestureTraining>();
  tr->add_option("EXAMPLES", ta->examples, "Trajectory file (JSON Lines)");
  tr->add_option("--spec", ta->spec, "Model spec (default: the domain's models file)");
  tr->add_option("--domain", ta->domain,
                 "Domain name (data/domains/NAME) or folder/file (default construction)");
  tr->add_option("--out", ta->out, "Model file to write")->required();
  tr->add_flag("--generated", ta->generated,
               "Train the construction models on generated persons instead of EXAMPLES");
  on_run(tr, invocation, [ta] {
    if (ta->examples.empty() && !ta->generated)
      return fail("gestures train", "give EXAMPLES or --generated", 2);
    return failed(train_gestures(*ta, std::cerr), "werkbank gestures train: ") ? 1 : 0;
  });

  auto* ev = g->add_subcommand("eval", "Accuracy on test examples, next to the $1 recogniser");
  auto eo = std::make_shared<IsolatedGestureOptions>();
  auto subjects = std::make_shared<std::array<std::string, 2>>();
  ev->add_option("--models", eo->models, "Trained model file");
  ev->add_option("--train", eo->train, "Train on these examples (with --spec)");
  ev->add_option("--test", eo->test, "Test examples")->required();
  ev->add_option("--spec", eo->spec, "Spec for --train (default data/gestures/one_hand.json)");
  ev->add_option("--train-subjects", (*subjects)[0], "Only these subjects (a,b,…) of --train");
  ev->add_option("--test-subjects", (*subjects)[1], "Only these subjects of --test");
  ev->add_option("--train-split", eo->train_split, "Only examples with this \"split\" value");
  ev->add_option("--test-split", eo->test_split, "Only examples with this \"split\" value");
  ev->add_option("--samples", eo->samples, "Override N");
  auto eval_json = std::make_shared<bool>(false);
  ev->add_flag("--json", *eval_json, "One JSON object: counts and the three accuracies");
  on_run(ev, invocation, [eo, subjects, eval_json] {
    eo->train_subjects = subject_list((*subjects)[0]);
    eo->test_subjects = subject_list((*subjects)[1]);
    return failed(evaluate_gestures(*eo, *eval_json, std::cout), "werkbank gestures eval: ") ? 1
                                                                                             : 0;
  });

  auto* rc = g->add_subcommand("recognise", "Continuous recognition of a hands stream");
  rc->alias("recognize");
  auto ra = std::make_shared<pipeline::ActivityRunOptions>();
  rc->add_option("--models", ra->models,
                 "Trained two-hand model file (default: the domain's models file)");
  rc->add_option("--domain", ra->domain,
                 "Domain name (data/domains/NAME) or folder/file (default construction)");
  rc->add_option("--out", ra->out, "Write the stream here (default: standard output)");
  rc->add_option("OBS", ra->input, "Hands stream (JSON Lines; - for standard input)")->required();
  on_run(rc, invocation, [ra] {
    const char* who = "werkbank gestures recognise: ";
    return failed(pipeline::recognise_activities(*ra, lines_to_stderr("")), who) ? 1 : 0;
  });

  setup_eval_activities(root, invocation);
}

int demo_gestures(DemoContext& context) { return eval::gestures_demo(context.out); }

const CommandRegistration registration{70, &setup};
const DemoRegistration demo{70, "Hand tracking and activity recognition", &demo_gestures};

}  // namespace
}  // namespace werkbank::app
