// What a program says its printout holds, and a printout read back by it.
//
// A program declares each kind of line it prints with the assembler's
// `.printout "..."` directive, next to the orders that print it; the
// assembler checks the declaration and keeps it in the image (a `printout`
// line, docs/machine.md), so the scales live in the program's source only:
//
//   cycle E E1:18 E2:18           a line "E w w" a cycle; E1 = w x 2^18, ...
//   cycle - E1:12 E2:12 from 1    an untagged line a cycle, the first cycle 1
//   stop T cycle:39 -- the mesh has tangled (2J <= 0)
//   dump P x:6 y:6                a line "P", then a line "w w" a point
//   dump - x:6 y:6                the last lines, unmarked (their number is the run's)
//
// Every printed word is 14 octal digits (PRW), a 40-bit fraction; a field
// NAME:S is that fraction times 2^S (S = 39 reads it as a whole number).
#pragma once

#include <string>
#include <vector>

#include "emulator/files/input_error.hpp"
#include "emulator/word.hpp"

namespace maniac {

struct PrintoutField {
  std::string name;
  int scale = 0;  // value = fraction x 2^scale
  bool operator==(const PrintoutField&) const = default;
};

struct PrintoutShape {
  enum class Role { Cycle, Stop, Dump };
  Role role = Role::Cycle;
  std::string tag;  // the line's first token; empty: an untagged line
  std::vector<PrintoutField> fields;
  int first_cycle = 0;  // Cycle: the cycle of the first such line
  std::string note;     // after "--": what the line means
  bool operator==(const PrintoutShape&) const = default;
};

// One declaration; `where` locates its text (column: its first character),
// and an error points at the offending word within it.
PrintoutShape parse_printout_shape(const std::string& text, const Location& where);
// The same for a reader with its own diagnostics (the assembler): throws
// PrintoutSyntaxError, `column` 0-based within `text`.
struct PrintoutSyntaxError {
  int column = 0;
  std::string what, expected;
};
PrintoutShape read_printout_shape(const std::string& text);
std::string format_printout_shape(const PrintoutShape& shape);  // the text parse_printout_shape reads
// Two declarations no printout line could tell apart, else empty.
std::string printout_conflict(const std::vector<PrintoutShape>& shapes);

struct DecodedPrintout {
  struct Row {
    int line = 0;  // in the printout, 1-based
    std::vector<double> values;
  };
  struct Cycle {
    int cycle = 0;
    Row row;
  };
  struct Stop {
    std::size_t shape = 0;  // index into shapes
    Row row;
  };
  struct Dump {
    std::size_t shape = 0;
    int after_cycle = -1;  // the last cycle printed before it (-1: none)
    std::vector<Row> rows;
  };
  std::vector<PrintoutShape> shapes;  // the declarations it was read by
  int cycle_shape = -1;               // index of the cycle line's, -1: none
  std::vector<Cycle> cycles;
  std::vector<Stop> stops;
  std::vector<Dump> dumps;
};

// Reads `text` (the printer's output; `file` names it in errors) by the
// shapes. An unmarked dump ("dump -") takes the last `unmarked_dump_rows`
// untagged lines. Throws InputError at the first line no shape matches.
DecodedPrintout decode_printout(const std::vector<PrintoutShape>& shapes, const std::string& text, const std::string& file,
                                int unmarked_dump_rows = 0);

// The decoded printout as tables, for people: the cycles, then each stop and dump.
std::string format_decoded_printout(const DecodedPrintout& p);

}  // namespace maniac
