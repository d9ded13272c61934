// Errors as the user sees them:
//
//   prog.mas:12:9: error: unknown order 'LAOD'
//           LAOD  x
//           ^~~~
//   prog.mas:3:1: note: in expansion of macro CALL
//
// Every error of a run is collected before anything is printed, so one run
// reports them all; the assembler then writes no file.
#pragma once

#include <string>
#include <vector>

#include "asm/source.hpp"
#include "emulator/files/input_error.hpp"

namespace maniac::assembly {

struct Note {
  Location where;
  std::string text;
};

struct Diagnostic {
  Location where;
  std::string message;
  std::string source_line;  // the line shown under the message (may be empty)
  int width = 1;            // how many columns the caret line underlines
  std::vector<Note> notes;
  long order = 0;  // where it falls in the run (source order), for sorting
};

std::string format_diagnostic(const Diagnostic& d);

// A name as the programmer wrote it (macro locals lose their expansion number).
std::string shown_name(std::string_view name);

// Turns positions in logical lines into located diagnostics.
class Reporter {
 public:
  Reporter(const std::vector<SourceFile>& files, const std::vector<Expansion>& expansions)
      : files_(files), expansions_(expansions) {}

  // An error at 0-based `column` of a logical line, underlining `width` columns.
  void error(const LogicalLine& line, int column, int width, std::string message);
  // An error about a file as a whole, or a line of it (column 0-based, -1 for none).
  void error_at(Origin origin, int column, int width, std::string message);
  void error_in_file(const std::string& file, std::string message);

  // In source order (the passes find them in their own order).
  std::vector<Diagnostic> diagnostics() const;
  bool any() const { return !diagnostics_.empty(); }
  // Past kMaxErrors the rest are counted, not kept: a file that is not
  // assembly at all would otherwise bury the first, useful messages.
  bool full() const { return diagnostics_.size() >= kMaxErrors; }
  static constexpr size_t kMaxErrors = 200;
  // The reader stopped reading because the list is full.
  void stopped() { dropped_ = dropped_ == 0 ? 1 : dropped_; }

 private:
  Location location(Origin origin, int column) const;
  std::string line_text(Origin origin) const;

  const std::vector<SourceFile>& files_;
  const std::vector<Expansion>& expansions_;
  std::vector<Diagnostic> diagnostics_;
  long current_order_ = 0;
  size_t dropped_ = 0;
};

}  // namespace maniac::assembly
