#include "commands.hpp"

#include <array>
#include <iostream>

namespace construe::cli {

// Declared here, defined in the cmd_*.cpp files.
int run_version(Args args);
int run_analyze(Args args);
int run_ntuple(Args args);
int run_run(Args args);
int run_eval(Args args);
int run_compare(Args args);
int run_coverage(Args args);
int run_chat(Args args);
int run_serve(Args args);

namespace {

constexpr std::array kCommands{
    Command{"analyze", "analyse sentences; print one JSON record each (tree, SemSpec)",
            run_analyze},
    Command{"ntuple", "sentences to n-tuples (JSON), sharing discourse state", run_ntuple},
    Command{"version", "print the version of ecg and of the table format", run_version},
    Command{"run", "run n-tuples against a box world; print one JSON record each", run_run},
    Command{"eval", "run corpora end to end, check every expectation, store the run (SQLite)",
            run_eval},
    Command{"compare", "what broke, got fixed or changed between two stored eval runs",
            run_compare},
    Command{"coverage",
            "which constructions, schemas, tokens and forms a corpus uses; dead grammar",
            run_coverage},
    Command{"chat", "talk to the robot: a dialog on the terminal, or a script replayed", run_chat},
    Command{"serve", "the workbench in a browser: a local web page and a JSON HTTP API", run_serve},
};

}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

}  // namespace construe::cli
