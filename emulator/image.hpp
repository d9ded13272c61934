// The memory image: what the assembler writes and the machine loads.
//
//   maniac-image 2
//   start 0000 L          ; optional: where control begins (default 0000 L)
//   sym loop 0012         ; optional: a symbol and its value, for the monitor
//   sym ptens 0014 R      ; a label on a right order keeps its half (version 2)
//   printout cycle E E1:18 E2:18   ; optional: a line the program prints (emulator/printout.hpp)
//   0000 01000100500145   ; address (octal, < 2000) and word (14 octal digits)
//
// Words not listed are zero. Each address appears at most once. Version 1
// (no halves) is still read. The full format is in docs/machine.md.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/orders.hpp"
#include "emulator/printout.hpp"
#include "emulator/word.hpp"

namespace maniac {

struct Symbol {
  std::string name;
  std::uint32_t value;
  bool right = false;  // a label on a right order: the monitor stops there, not at the left order
  bool operator==(const Symbol&) const = default;
};

struct Image {
  std::array<Word, kMemoryWords> words{};
  std::bitset<kMemoryWords> present;  // listed in the file (the rest are zero)
  std::uint32_t start_word = 0;
  bool start_right = false;
  std::vector<Symbol> symbols;
  std::vector<PrintoutShape> printout;  // the program's .printout declarations, in source order

  void set(std::uint32_t address, Word w) {
    words[address] = w;
    present.set(address);
  }
  bool operator==(const Image&) const = default;
};

// Throws InputError naming the file, line and column of the first bad item.
Image parse_image(const std::string& file_name, std::string contents);
Image load_image(const std::string& path);
std::string format_image(const Image& image);
void save_image(const std::string& path, const Image& image);  // atomic

}  // namespace maniac
