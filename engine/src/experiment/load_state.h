// What the experiment loader keeps while it reads one experiment: the problems found so far,
// where each value came from, and which values could not be read (private to the module).
#pragma once

#include "experiment/experiment.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace haptex::experiment_detail {

struct LoadState {
  std::string source;                            // the experiment file, as named in messages
  std::vector<std::string> problems;             // "file:line:col: key.path: what; allowed"
  std::map<std::string, SourceLocation> where;   // key path -> where its current value came from
  std::set<std::string> unreadable;              // key paths whose value could not be read
  std::string object_file;                       // resolved object file, if one was read

  // Adds "at: path: what".
  void problem(const SourceLocation& at, const std::string& path, const std::string& what);

  // Where the value at `path` came from. A value left at its default has no location of its own:
  // then the nearest enclosing key that has one, else the experiment file itself. `own` tells
  // which case it was.
  SourceLocation locate(const std::string& path, bool* own = nullptr) const;
  bool given(const std::string& path) const { return where.count(path) != 0; }

  // True when `path`, a key inside it or a key enclosing it could not be read; its checks are
  // skipped so that one bad value does not cause a string of follow-up complaints.
  bool is_unreadable(const std::string& path) const;

  // Forgets the locations of everything inside `path` (not `path` itself), when its value is
  // replaced as a whole (a list, or the object when an object file is read).
  void forget_inside(const std::string& path);
};

// True when `prefix` is `path` or one of its enclosing key paths ("a.b" encloses "a.b.c", "a.b[0]").
bool encloses(const std::string& prefix, const std::string& path);

// The checks of meaning on the final config (ranges, cross-field constraints); adds problems.
void check_experiment(const ExperimentConfig& config, LoadState& state);

}  // namespace haptex::experiment_detail
