// What the reader hands the later passes: statements in source order, the
// symbols they define, and the logical lines they came from.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "asm/expression.hpp"
#include "asm/source.hpp"
#include "emulator/orders.hpp"

namespace maniac::assembly {

// The three places a word can be laid out.
enum class Section : std::uint8_t { Memory, Tape, Drum };

// Orders whose left/right form the assembler picks from the target's half:
// JMP -> JMPL/JMPR, JGE -> JGEL/JGER, STA -> STAL/STAR. The orders themselves
// come from kOrders; only these three convenience names are the assembler's.
struct HalfPair {
  std::string_view name;
  Op left;
  Op right;
};
inline constexpr HalfPair kHalfPairs[] = {
    {"JMP", Op::JumpLeft, Op::JumpRight},
    {"JGE", Op::JumpPlusLeft, Op::JumpPlusRight},
    {"STA", Op::StoreAddrLeft, Op::StoreAddrRight},
};
const HalfPair* find_half_pair(std::string_view name);  // case-insensitive

// The no-op that fills a right half left empty (before data, .left, .org and
// at the end): a left shift by no places. It changes nothing if executed, so
// falling through a padded word is safe.
inline constexpr Order kPadOrder{static_cast<std::uint8_t>(Op::ShiftLeft), 0};

struct LabelDef {
  std::string name;
  int column = 0;
  int width = 1;
};

// A directive argument or an order's operand.
struct Argument {
  ExprPtr expr;           // an integer expression, or
  std::string decimal;    // a decimal literal (.frac, .scaled), without sign
  bool negative = false;  // a '-' written before the decimal literal
  int column = 0;
  int width = 1;
};

struct Statement {
  enum class Kind {
    Labels,   // only labels: they name the next thing laid out
    Order,    // an order from kOrders, or a half pair
    Word,     // .word e, ...   raw 40-bit words
    Frac,     // .frac x, ...   fractions
    Scaled,   // .scaled x, e   x * 2^-e
    Addr,     // .addr e, ...   e in the right address field
    Reserve,  // .reserve n     n zero words, not written into the image
    Org,      // .org e
    Left,     // .left          the next order goes in a left half
    Start,    // .start e       where control begins
    Tape,     // .tape          what follows goes on the input tape
    Drum,     // .drum e        what follows goes on the drum from address e
    Memory,   // .memory        back to the Williams memory
    Equ,      // .equ name, e
    Printout, // .printout "..."  a line the program prints (emulator/printout.hpp), kept in the image
  };
  Kind kind = Kind::Labels;
  int line = 0;  // index into Program::lines
  std::vector<LabelDef> labels;
  const OrderInfo* order = nullptr;  // Kind::Order, unless a half pair
  const HalfPair* pair = nullptr;
  bool half_named = false;  // Stallings' M(x,20:39): the form names the half, whatever x's label says
  bool pair_word = false;   // the left order of a .pair: starts a word, its labels name the word (no half)
  int head_column = 0;  // the mnemonic or directive
  int head_width = 1;
  std::vector<Argument> args;
  std::string equ_name;  // Kind::Equ
  std::string printout;  // Kind::Printout: the declaration, checked

  // Filled by the layout.
  Section section = Section::Memory;
  std::int64_t address = 0;  // first word (memory, tape index, drum address)
  Half half = Half::None;    // orders: which half
  std::int64_t words = 0;    // words it takes (orders: 0; they share words)
  bool placed = false;
  bool pad_before = false;   // the layout filled a right half with the pad order first
  std::int64_t pad_address = 0;
  Value here;                // '.' for this statement
};

struct SymbolInfo {
  enum class Kind { Label, Equ };
  std::string name;
  Kind kind = Kind::Label;
  int statement = -1;  // the defining statement
  int line = -1;       // the defining logical line
  int column = 0;
  int width = 1;
  // Labels: set by the layout.
  bool placed = false;
  Section section = Section::Memory;
  Value value;
  // Equs: evaluated on first use.
  enum class State { Unresolved, Resolving, Done, Failed } state = State::Unresolved;
  std::vector<int> references;  // logical lines that use the name
  std::vector<int> redefinitions;  // logical lines that tried to define it again
};

struct Program {
  std::vector<SourceFile> files;
  std::vector<Expansion> expansions;
  std::vector<LogicalLine> lines;
  std::vector<Statement> statements;
  std::vector<SymbolInfo> symbols;
  std::map<std::string, int> symbol_index;
  // Names used but never defined, with the lines that use them.
  std::map<std::string, std::vector<int>> undefined;

  SymbolInfo* find(const std::string& name) {
    const auto it = symbol_index.find(name);
    return it == symbol_index.end() ? nullptr : &symbols[static_cast<size_t>(it->second)];
  }
};

}  // namespace maniac::assembly
