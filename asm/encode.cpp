#include "asm/encode.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "asm/decimal.hpp"

namespace maniac::assembly {

namespace {

class Encoder {
 public:
  Encoder(Program& program, Names& names, const Layout& layout, Reporter& report, Encoded& out)
      : program_(program), names_(names), layout_(layout), report_(report), out_(out) {}

  void run() {
    out_.rows.assign(program_.lines.size(), {});
    names_.set_final(true);
    for (Statement& s : program_.statements) {
      names_.set_line(s.line);
      if (s.pad_before) pad_row(s.line, s.pad_address);
      statement(s);
    }
    if (layout_.final_pad >= 0 && !program_.lines.empty())
      pad_row(static_cast<int>(program_.lines.size()) - 1, layout_.final_pad);
    build_image();
  }

 private:
  const LogicalLine& line_of(const Statement& s) const { return program_.lines[static_cast<size_t>(s.line)]; }
  void error(const Statement& s, int column, int width, std::string message) {
    report_.error(line_of(s), column, width, std::move(message));
  }
  void error(const Statement& s, const Argument& a, std::string message) { error(s, a.column, a.width, std::move(message)); }

  bool value_of(const Statement& s, const Argument& a, Value& v) {
    const EvalResult r = evaluate(*a.expr, names_, s.here);
    if (r.status == EvalStatus::Ok) {
      v = r.value;
      return true;
    }
    if (r.error) report_.error(line_of(s), r.error->column, r.error->width, r.error->message);
    return false;
  }

  void pad_row(int line, std::int64_t word) {
    set_half(word, true, kPadOrder);
    ListingRow row;
    row.content = ListingRow::Content::Order;
    row.located = true;
    row.address = word;
    row.half = Half::Right;
    row.order = kPadOrder;
    row.pad = true;
    out_.rows[static_cast<size_t>(line)].push_back(row);
  }

  void set_half(std::int64_t word, bool right, Order o) {
    if (word < 0 || word >= kMemoryWords) return;
    const auto a = static_cast<size_t>(word);
    const unsigned shift = right ? 0 : kOrderBits;
    bits_[a] = (bits_[a] & ~(std::uint64_t{kOrderMask} << shift)) | (std::uint64_t{join_order(o)} << shift);
    present_[a] = true;
  }

  void put_word(const Statement& s, std::int64_t index, Word w) {
    const std::int64_t at = s.address + index;
    ListingRow row;
    row.content = ListingRow::Content::Word;
    row.located = true;
    row.section = s.section;
    row.address = at;
    row.word = w;
    out_.rows[static_cast<size_t>(s.line)].push_back(row);
    switch (s.section) {
      case Section::Memory:
        if (at >= 0 && at < kMemoryWords) {
          bits_[static_cast<size_t>(at)] = maniac::bits(w);
          present_[static_cast<size_t>(at)] = true;
        }
        break;
      case Section::Tape:
        if (out_.tape.size() <= static_cast<size_t>(at)) out_.tape.resize(static_cast<size_t>(at) + 1, 0);
        out_.tape[static_cast<size_t>(at)] = w;
        break;
      case Section::Drum: out_.drum[at] = w; break;
    }
  }

  void statement(Statement& s) {
    if (!s.placed && s.kind != Statement::Kind::Labels) return;  // the layout already reported why
    switch (s.kind) {
      case Statement::Kind::Labels:
      case Statement::Kind::Left:
      case Statement::Kind::Org:
      case Statement::Kind::Tape:
      case Statement::Kind::Drum:
      case Statement::Kind::Memory: return;
      case Statement::Kind::Printout: out_.image.printout.push_back(read_printout_shape(s.printout)); return;
      case Statement::Kind::Equ: {
        Value v;
        const SymbolInfo* sym = program_.find(s.equ_name);
        if (sym == nullptr || sym->statement != static_cast<int>(&s - program_.statements.data())) return;
        Expr self;
        self.kind = Expr::Kind::Name;
        self.name = s.equ_name;
        names_.set_line(-1);  // the definition is not a use
        if (names_.resolve(s.equ_name, self, v) == Lookup::Found) {
          ListingRow row;
          row.content = ListingRow::Content::Value;
          row.value = v.number;
          row.half = v.half;
          out_.rows[static_cast<size_t>(s.line)].push_back(row);
        }
        return;
      }
      case Statement::Kind::Order: order(s); return;
      case Statement::Kind::Word:
        for (size_t i = 0; i < s.args.size(); ++i) {
          Value v;
          if (!value_of(s, s.args[i], v)) continue;
          if (v.number < kWordMin || v.number > static_cast<std::int64_t>(kWordMask)) {
            error(s, s.args[i],
                  fmt::format("{} does not fit a 40-bit word (expected -2^39 to 2^40-1; octal up to 0o{:o})", v.number,
                              kWordMask));
            continue;
          }
          put_word(s, static_cast<std::int64_t>(i), from_bits(static_cast<std::uint64_t>(v.number)));
        }
        return;
      case Statement::Kind::Addr:
        for (size_t i = 0; i < s.args.size(); ++i) {
          Value v;
          if (!value_of(s, s.args[i], v)) continue;
          if (v.number < 0 || v.number > static_cast<std::int64_t>(kAddressMask)) {
            error(s, s.args[i], fmt::format("{} does not fit an address field (expected 0 to 4095)", v.number));
            continue;
          }
          put_word(s, static_cast<std::int64_t>(i), v.number);
        }
        return;
      case Statement::Kind::Frac:
        for (size_t i = 0; i < s.args.size(); ++i) {
          const DecimalResult r = decimal_to_word(s.args[i].decimal, s.args[i].negative, 0);
          if (!r.ok) {
            error(s, s.args[i], r.problem);
            continue;
          }
          put_word(s, static_cast<std::int64_t>(i), r.word);
        }
        return;
      case Statement::Kind::Scaled: {
        Value e;
        if (!value_of(s, s.args[1], e)) return;
        if (e.number < -kMaxScaleExponent || e.number > kMaxScaleExponent) {
          error(s, s.args[1], fmt::format("scale exponent {} is out of range (expected -{} to {})", e.number,
                                          kMaxScaleExponent, kMaxScaleExponent));
          return;
        }
        const DecimalResult r = decimal_to_word(s.args[0].decimal, s.args[0].negative, static_cast<int>(e.number));
        if (!r.ok) {
          error(s, s.args[0], r.problem);
          return;
        }
        put_word(s, 0, r.word);
        return;
      }
      case Statement::Kind::Reserve: {
        if (s.section == Section::Tape) {
          // The tape is read in order: a reservation there is zero words on it.
          for (std::int64_t k = 0; k < s.words; ++k) put_word(s, k, 0);
          if (s.words > 0) return;
        }
        ListingRow row;
        row.located = true;
        row.section = s.section;
        row.address = s.address;
        out_.rows[static_cast<size_t>(s.line)].push_back(row);
        return;
      }
      case Statement::Kind::Start: {
        Value v;
        if (!value_of(s, s.args[0], v)) return;
        if (v.number < 0 || v.number >= kMemoryWords) {
          error(s, s.args[0], fmt::format("start address {} is outside memory (expected 0 to 1023)", v.number));
          return;
        }
        start_ = v;
        return;
      }
    }
  }

  void order(Statement& s) {
    const std::string_view written = s.order ? s.order->mnemonic : s.pair->name;
    const Operand kind = s.order ? s.order->operand : Operand::JumpTarget;
    Value v{0, Half::None};
    if (!s.args.empty()) {
      if (!value_of(s, s.args[0], v)) return;
    } else if (kind == Operand::Count) {
      v.number = 1;  // LSH and RSH alone shift one place
    }
    const OrderInfo* info = s.order;
    if (s.pair != nullptr) {
      if (v.half == Half::None && s.pair->left == Op::StoreAddrLeft) {
        error(s, s.args[0],
              fmt::format("STA cannot tell which address field to set: the target has no half (use a label on an "
                          "order, write :L or :R, or use STAL / STAR)"));
        return;
      }
      info = order_info(static_cast<unsigned>(v.half == Half::Right ? s.pair->right : s.pair->left));
    }
    const auto in_range = [&](std::int64_t low, std::int64_t high, const char* what) {
      if (v.number >= low && v.number <= high) return true;
      error(s, s.args[0], fmt::format("{} {} is out of range for {} (expected {} to {})", what, v.number, written, low, high));
      return false;
    };
    switch (kind) {
      case Operand::None: break;
      case Operand::Memory:
      case Operand::JumpTarget:
        if (!in_range(0, kMemoryWords - 1, "address")) return;
        break;
      case Operand::Count:
        if (!in_range(0, kAddressMask, "shift count")) return;
        break;
      case Operand::Character:
        if (!in_range(0, 41, "printer character code")) return;
        break;
    }
    // An explicit left/right order must agree with a target that has a half.
    if (s.pair == nullptr && !s.half_named && v.half != Half::None) {
      const Op op = info->op;
      const bool left_order = op == Op::JumpLeft || op == Op::JumpPlusLeft || op == Op::StoreAddrLeft;
      const bool right_order = op == Op::JumpRight || op == Op::JumpPlusRight || op == Op::StoreAddrRight;
      if ((left_order && v.half == Half::Right) || (right_order && v.half == Half::Left)) {
        error(s, s.args[0],
              fmt::format("{} works on the {} half, but its target is a {} half (write :{} to mean the other half, "
                          "or let {} choose)",
                          written, left_order ? "left" : "right", left_order ? "right" : "left",
                          left_order ? 'L' : 'R',
                          op == Op::StoreAddrLeft || op == Op::StoreAddrRight ? "STA"
                          : op == Op::JumpLeft || op == Op::JumpRight         ? "JMP"
                                                                              : "JGE"));
        return;
      }
    }
    const Order o{static_cast<std::uint8_t>(info->op), static_cast<std::uint16_t>(v.number & kAddressMask)};
    set_half(s.address, s.half == Half::Right, o);
    ListingRow row;
    row.content = ListingRow::Content::Order;
    row.located = true;
    row.address = s.address;
    row.half = s.half;
    row.order = o;
    out_.rows[static_cast<size_t>(s.line)].push_back(row);
  }

  void build_image() {
    Image& image = out_.image;
    for (size_t a = 0; a < kMemoryWords; ++a)
      if (present_[a]) image.set(static_cast<std::uint32_t>(a), from_bits(bits_[a]));
    image.start_word = static_cast<std::uint32_t>(start_.number);
    image.start_right = start_.half == Half::Right;
    for (const SymbolInfo& s : program_.symbols) {
      if (s.kind != SymbolInfo::Kind::Label || !s.placed || s.section != Section::Memory || s.name[0] == '@') continue;
      if (s.value.number < 0 || s.value.number > kMemoryWords) continue;
      image.symbols.push_back({s.name, static_cast<std::uint32_t>(s.value.number), s.value.half == Half::Right});
    }
    // Sorted by value, then name: the order the disassembler writes them back in.
    std::sort(image.symbols.begin(), image.symbols.end(), [](const Symbol& a, const Symbol& b) {
      return a.value != b.value ? a.value < b.value : a.name < b.name;
    });
    for (const Statement& s : program_.statements) {
      if (!s.placed) continue;
      if (s.section == Section::Tape) out_.has_tape = true;
      if (s.section == Section::Drum) out_.has_drum = true;
    }
  }

  Program& program_;
  Names& names_;
  const Layout& layout_;
  Reporter& report_;
  Encoded& out_;
  std::array<std::uint64_t, kMemoryWords> bits_{};
  std::array<bool, kMemoryWords> present_{};
  Value start_{0, Half::Left};
};

}  // namespace

void encode(Program& program, Names& names, const Layout& layout, Reporter& report, Encoded& out) {
  Encoder(program, names, layout, report, out).run();
}

}  // namespace maniac::assembly
