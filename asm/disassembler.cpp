#include "asm/disassembler.hpp"

#include <fmt/format.h>

#include <map>
#include <optional>

#include "emulator/charset.hpp"
#include "asm/lexer.hpp"
#include "asm/program.hpp"
#include "emulator/files/text_lines.hpp"

namespace maniac::assembly {

namespace {

bool plain_name(const std::string& s) {
  if (s.empty() || !identifier_start(s[0])) return false;
  for (char c : s)
    if (!identifier_char(c)) return false;
  // A name that reads as an order would start a statement, not a label.
  return true;
}

// Whether an order, written by the disassembler, assembles back to itself.
bool clean(Order o) {
  const OrderInfo* info = order_info(o.code);
  if (info == nullptr) return false;
  switch (info->operand) {
    case Operand::None: return o.address == 0;
    case Operand::Memory:
    case Operand::JumpTarget: return o.address < kMemoryWords;
    case Operand::Count: return true;
    case Operand::Character: return charset::valid(o.address);
  }
  return false;
}

std::string character_literal(unsigned code) {
  const char c = charset::character(code);
  if (c == '\n') return "'\\n'";
  return fmt::format("'{}'", c);
}

class Writer {
 public:
  explicit Writer(const Image& image) : image_(image) {
    for (const Symbol& s : image.symbols)
      if (plain_name(s.name) && s.value < kMemoryWords && !names_.count(s.value)) names_[s.value] = s.name;
  }

  std::string order_text(Order o) const {
    const OrderInfo& info = *order_info(o.code);
    switch (info.operand) {
      case Operand::None: return std::string(info.mnemonic);
      case Operand::Count: return fmt::format("{:<6} {}", info.mnemonic, o.address);
      case Operand::Character: return fmt::format("{:<6} {}", info.mnemonic, character_literal(o.address));
      case Operand::Memory:
      case Operand::JumpTarget: {
        const auto n = names_.find(o.address);
        std::string target = n != names_.end() ? n->second : fmt::format("0o{:o}", o.address);
        if (n != names_.end() && info.operand == Operand::JumpTarget) {
          // A label names its word's left order: say which half is meant.
          const bool right = info.op == Op::JumpRight || info.op == Op::JumpPlusRight;
          target += right ? ":R" : ":L";
        }
        if (n != names_.end() && (info.op == Op::StoreAddrLeft || info.op == Op::StoreAddrRight))
          target += info.op == Op::StoreAddrRight ? ":R" : ":L";
        return fmt::format("{:<6} {}", info.mnemonic, target);
      }
    }
    return "";
  }

  static bool orders_fit(Word w) { return clean(order_at(w, false)) && clean(order_at(w, true)); }
  // A zero word is data (.word 0) unless a label names its right order.
  static bool written_as_orders(Word w) { return w != 0 && orders_fit(w); }

  std::string comment(Word w) const {
    const Order l = order_at(w, false), r = order_at(w, true);
    auto show = [&](Order o) {
      const OrderInfo* info = order_info(o.code);
      return info ? fmt::format("{} {:o}", info->mnemonic, o.address) : fmt::format("?{:o} {:o}", o.code, o.address);
    };
    return fmt::format("{} / {}; {}", show(l), show(r), to_fraction(w));
  }

  std::string run() {
    std::string out = "; disassembled by maniac disasm\n";
    if (image_.start_word != 0 || image_.start_right)
      out += fmt::format("        .start 0o{:o}:{}\n", image_.start_word, image_.start_right ? 'R' : 'L');
    // The printout's declarations, as the source gave them (a quote cannot be written in a string).
    for (const PrintoutShape& p : image_.printout) {
      const std::string text = format_printout_shape(p);
      out += text.find('"') == std::string::npos ? fmt::format("        .printout \"{}\"\n", text)
                                                 : fmt::format("; printout {} cannot be written as a .printout\n", text);
    }
    // Symbols that cannot be labels (the assembler could not have written them).
    for (const Symbol& s : image_.symbols)
      if (!plain_name(s.name) || s.value >= kMemoryWords)
        out += fmt::format("; symbol {} = {:o} cannot be written as a label\n", s.name, s.value);
    // Labels on right orders go between a word's two orders; a word that is
    // not written as orders has no right order a label can name.
    std::multimap<std::uint32_t, std::string> labels, right_labels;
    for (const Symbol& s : image_.symbols) {
      if (!plain_name(s.name) || s.value > kMemoryWords) continue;
      if (!s.right) {
        labels.emplace(s.value, s.name);
      } else if (s.value < kMemoryWords && image_.present.test(s.value) && orders_fit(image_.words[s.value])) {
        right_labels.emplace(s.value, s.name);
      } else {
        out += fmt::format("; symbol {} = {:o} R cannot be written as a label (no right order there)\n", s.name, s.value);
      }
    }

    std::uint32_t at = 0;  // where the assembler will put the next word
    for (std::uint32_t a = 0; a <= kMemoryWords; ++a) {
      const bool present = a < kMemoryWords && image_.present.test(a);
      const auto [first, last] = labels.equal_range(a);
      if (!present && first == last) continue;
      if (at != a) out += fmt::format("        .org   0o{:o}\n", a);
      at = a;
      for (auto it = first; it != last; ++it) out += it->second + ":\n";
      if (!present) {
        // Labels with nothing at their word: a reservation of no words holds them.
        out += "        .reserve 0\n";
        continue;
      }
      const Word w = image_.words[a];
      const Order l = order_at(w, false), r = order_at(w, true);
      const auto [rfirst, rlast] = right_labels.equal_range(a);
      if (written_as_orders(w) || rfirst != rlast) {
        out += fmt::format("        {:<22}; {:04o} L\n", order_text(l), a);
        for (auto it = rfirst; it != rlast; ++it) out += it->second + ":\n";
        out += fmt::format("        {:<22}; {:04o} R\n", order_text(r), a);
      } else {
        out += fmt::format("        .word  0o{:<16}; {:04o}  {}\n", octal_word(w), a, comment(w));
      }
      at = a + 1;
    }
    if (image_.present.none() && image_.symbols.empty()) out += "        .org   0                ; the image holds no words\n";
    return out;
  }

 private:
  const Image& image_;
  std::map<std::uint32_t, std::string> names_;  // first name at each address, for operands
};

}  // namespace

std::string disassemble(const Image& image) { return Writer(image).run(); }

}  // namespace maniac::assembly
