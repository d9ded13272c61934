// The monitor's command language: words, quoted strings, numbers, symbolic
// addresses and machine times. Everything a command reads goes through Args,
// and every complaint is a CommandError whose text is one line saying what
// was expected, so no command can crash on bad input.
//
// Conventions (docs/monitor.md):
//   - addresses and words are octal, as the monitor prints them; counts are decimal;
//     prefixes override: 0o17 octal, 0d15 decimal, 0x0f hexadecimal, 0b1111 binary;
//   - a number with a point is a fraction: 0.5, -0.25, -1.0;
//   - an address may be an expression of numbers and symbols: xpos+3, loop-1;
//   - a half-word is a location with L or R: 0012R, loop:L, xpos+1:R; a label
//     on a right order names that order (its image symbol keeps its half);
//   - a range is FROM..TO (inclusive), or as SIMH writes them LO-HI (plain
//     octal numbers) and LO/N (N words, decimal);
//   - a machine time has a unit: 250us, 1.5ms, 90s, 3min, 2h (ns also).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/image.hpp"
#include "emulator/profile.hpp"
#include "emulator/word.hpp"

namespace maniac::monitor {

// A one-line complaint about a command line.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Token {
  std::string text;
  bool quoted = false;
  std::size_t begin = 0, end = 0;  // offsets in the line
};

// Splits a line into words; "..." is one word (escapes \" \\ \n \t). '#' at
// the start of a word begins a comment. Throws CommandError for an open quote.
std::vector<Token> tokenize(std::string_view line);

// Splits an action list "cmd a; cmd b" at the semicolons outside quotes.
std::vector<std::string> split_actions(std::string_view text);

bool same_word(std::string_view a, std::string_view b);  // ignoring case

struct Location {
  std::uint32_t word = 0;
  std::optional<bool> right;  // set when a half was named (or is a right-order label's)
  bool half_of_label = false;  // right set only by the label: a whole word may still go there
  std::uint32_t slot() const { return 2 * word + (right.value_or(false) ? 1 : 0); }
};

struct Range {
  std::uint32_t first = 0, last = 0;  // words, inclusive
};

// Numbers. Each returns nullopt when the text is not of its kind.
std::optional<std::uint64_t> parse_number(std::string_view text, unsigned default_radix);
std::optional<double> parse_fraction(std::string_view text);  // must contain a '.'
std::optional<Nanoseconds> parse_time(std::string_view text, bool bare_is_ns);

class Symbols {
 public:
  Symbols() = default;
  explicit Symbols(std::vector<Symbol> symbols) : symbols_(std::move(symbols)) {}
  std::optional<std::uint32_t> find(std::string_view name) const;
  const Symbol* symbol(std::string_view name) const;  // nullptr: none of that name
  // "xpos", "xpos+3" (octal offset) or empty when no symbol is near.
  std::string name_of(std::uint32_t address) const;
  const std::vector<Symbol>& all() const { return symbols_; }
  bool empty() const { return symbols_.empty(); }

 private:
  std::vector<Symbol> symbols_;
};

// An expression of octal numbers and symbols joined by + and -.
std::optional<std::int64_t> evaluate(std::string_view text, const Symbols& symbols, std::string& why);

class Args {
 public:
  Args(std::string_view line, std::string command, std::string usage);

  bool done() const { return at_ >= tokens_.size(); }
  const Token* peek() const { return done() ? nullptr : &tokens_[at_]; }
  std::size_t remaining() const { return tokens_.size() - at_; }
  // The next word; `what` says what was expected if there is none.
  std::string next(std::string_view what);
  // Consumes the next word if it is `keyword` (ignoring case).
  bool accept(std::string_view keyword);
  void expect_end();
  // The raw text from the next word to the end of the line (consumes it all).
  std::string rest();

  // Typed readers; each consumes one word and throws with `what` on failure.
  std::uint64_t count(std::string_view what, std::uint64_t min = 1, std::uint64_t max = UINT64_MAX);
  Location location(const Symbols& symbols, std::string_view what);
  Range range(const Symbols& symbols, std::string_view what);  // ADDR, FROM..TO, LO-HI or LO/N
  Word word(const Symbols& symbols, std::string_view what);    // octal, fraction or expression
  Nanoseconds time(std::string_view what, bool bare_is_ns);

  [[noreturn]] void fail(const std::string& what) const;  // "<command>: <what>; usage: <usage>"
  const std::string& command() const { return command_; }

 private:
  std::vector<Token> tokens_;
  std::size_t at_ = 0;
  std::string line_, command_, usage_;
};

// The parts of the language shared by several commands.
Location parse_location(std::string_view text, const Symbols& symbols, std::string& why);
std::optional<Word> parse_word(std::string_view text, const Symbols& symbols, std::string& why);

}  // namespace maniac::monitor
