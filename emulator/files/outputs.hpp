// The one rule for a command's output files, so that a bad path loses no
// work and a failure loses no old file:
// - before any work, every output is checked: its folder exists and takes a
//   new file, it is not a folder, it is none of the command's inputs and no
//   other output (check());
// - at the end, every output is written to a temporary file beside its
//   target, and only when all of them are written and flushed are they
//   renamed onto their targets (commit()): a failure (full disk) leaves
//   every old file and no new one, no temporary file either.
// An output that grows as the command runs (a trace) is a stream(), opened at
// once and renamed with the others.
#pragma once

#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "emulator/files/atomic_file.hpp"

namespace maniac {

class Outputs {
 public:
  // The files the command reads: no output may be one of them.
  explicit Outputs(std::vector<std::string> inputs = {}) : inputs_(std::move(inputs)) {}

  // Checks an output now (an empty path is no output). Throws
  // std::runtime_error: "cannot write PATH: why".
  void check(const std::string& path);
  // An output written as it is made, renamed into place by commit().
  AtomicStream& stream(const std::string& path);
  // An output's whole contents, written by commit().
  void put(const std::string& path, std::string contents);
  // Writes every put() and stream() output, then renames them all.
  void commit();

 private:
  std::vector<std::string> inputs_, checked_;
  std::vector<std::pair<std::string, std::string>> staged_;
  std::deque<AtomicStream> streams_;  // a deque: a stream() reference stays valid
};

// A command's output folder (`--out DIR`), made now if it is missing, so
// that the files in it can be checked before any work. Only DIR itself is
// made: a missing parent is an error, as it is for an output file, so that a
// mistyped path makes no tree of folders. `with_parents`: a command's own
// default (out/stability, when no --out is given), made with its parents.
// Throws std::runtime_error: "cannot make the folder DIR: why (expected ...)".
void make_output_folder(const std::string& dir, bool with_parents = false);

// A folder of outputs made as a whole (the report): the files are written
// into a new folder beside `dir`, flushed, and that folder then takes the
// place of the old one in one rename (RENAME_EXCHANGE), the old one removed
// after. A kill at any moment leaves the old report or the new one, whole,
// never a mix (a leftover DIR.new.* or DIR.old.* folder at most). The old
// folder may hold only files of these names: anything else in it (`--out .`)
// refuses the whole before anything is written. `files` maps a name (no
// folder) to its contents. Throws std::runtime_error.
// `ours` names more files the old folder may hold, that this command writes
// in some runs and not others (an earlier report's pictures), gone with it.
void replace_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files,
                    const std::function<bool(const std::string&)>& ours = {});

// What replace_folder(dir, ..., ours) will need, checked before any work:
// the folder's parent exists and takes a new folder, `dir` is a folder or
// nothing, and holds only files `ours` names. Throws std::runtime_error.
void check_replaceable_folder(const std::string& dir, const std::function<bool(const std::string&)>& ours);

}  // namespace maniac
