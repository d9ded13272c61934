#include "asm/layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace maniac::assembly {

namespace {

class LayoutPass {
 public:
  LayoutPass(Program& program, Names& names, Reporter& report, Layout& layout)
      : program_(program), names_(names), report_(report), layout_(layout) {}

  void run() {
    for (size_t i = 0; i < program_.statements.size(); ++i) step(static_cast<int>(i));
    if (right_next_ && word_ < kMemoryWords) {
      layout_.final_pad = word_;
      layout_.owner[static_cast<size_t>(word_ * 2 + 1)] = -2;
      right_next_ = false;
      ++word_;
    }
    close_overflow();
    // Labels at the very end name the place after the last thing laid out.
    bind_pending(here_value(Half::None));
    if (!layout_.start_given) layout_.start = {0, Half::Left};
  }

 private:
  Statement& st(int i) { return program_.statements[static_cast<size_t>(i)]; }
  const LogicalLine& line_of(const Statement& s) { return program_.lines[static_cast<size_t>(s.line)]; }
  void error(const Statement& s, int column, int width, std::string message) {
    report_.error(line_of(s), column, width, std::move(message));
  }

  Value here_value(Half for_orders) const {
    switch (section_) {
      case Section::Memory: return {word_, for_orders == Half::None ? (right_next_ ? Half::Right : Half::Left) : for_orders};
      case Section::Tape: return {tape_, Half::None};
      case Section::Drum: return {drum_, Half::None};
    }
    return {};
  }

  void bind_pending(Value v) {
    for (int index : pending_) {
      for (const LabelDef& l : st(index).labels) {
        if (SymbolInfo* s = program_.find(l.name); s && s->statement == index && s->kind == SymbolInfo::Kind::Label) {
          s->placed = true;
          s->value = v;
          s->section = section_;
        }
      }
    }
    pending_.clear();
  }

  // Fill an open right half with the pad order, so the next item starts a word.
  void align(Statement& s) {
    if (section_ != Section::Memory || !right_next_) return;
    s.pad_before = true;
    s.pad_address = word_;
    occupy_half(word_, true, -2, s);
    right_next_ = false;
    ++word_;
  }

  // Record that `who` (a statement index, or -2 for the pad) holds a half.
  void occupy_half(std::int64_t word, bool right, int who, const Statement& s) {
    if (word >= kMemoryWords) {
      overflow(word, s);
      return;
    }
    int& owner = layout_.owner[static_cast<size_t>(word * 2 + (right ? 1 : 0))];
    if (owner != -1 && !reported_overlap_) {
      const std::string by = owner >= 0 ? fmt::format("line {}", program_.lines[static_cast<size_t>(st(owner).line)].origin.line)
                                        : std::string("a pad order");
      const int column = s.kind == Statement::Kind::Order ? s.head_column : s.head_column;
      error(s, column, s.head_width,
            fmt::format("word 0o{:o} {} is already used by {} (check the .org before this)", word, right ? 'R' : 'L', by));
      reported_overlap_ = true;  // one report per run of overlapping words
      return;
    }
    if (owner == -1) owner = who;
  }

  void overflow(std::int64_t word, const Statement& s) {
    if (!overflowing_) {
      overflowing_ = true;
      overflow_statement_ = static_cast<int>(&s - program_.statements.data());
      overflow_label_ = last_label_;
    }
    overflow_last_ = std::max(overflow_last_, word);
  }

  void close_overflow() {
    if (!overflowing_) return;
    overflowing_ = false;
    const Statement& s = st(overflow_statement_);
    const std::int64_t over = overflow_last_ - kMemoryWords + 1;
    const std::string who = overflow_label_.empty() ? std::string("code before any label")
                                                     : fmt::format("'{}'", shown_name(overflow_label_));
    error(s, s.head_column, s.head_width,
          fmt::format("{} runs {} word{} past the end of memory (to word 0o{:o}; the last word is 0o1777)", who, over,
                      over == 1 ? "" : "s", overflow_last_));
    overflow_last_ = 0;
  }

  void remember_labels(int index) {
    const Statement& s = st(index);
    if (!s.labels.empty()) {
      pending_.push_back(index);
      last_label_ = s.labels.back().name;
    }
  }

  bool in_memory(const Statement& s, const char* what) {
    if (section_ == Section::Memory) return true;
    error(s, s.head_column, s.head_width,
          fmt::format("{} cannot go on the {} (only .word, .frac, .scaled, .addr and .reserve can; .memory returns "
                      "to memory)",
                      what, section_ == Section::Tape ? "tape" : "drum"));
    return false;
  }

  // Words for data and reservations, in whichever section is current.
  void place_words(int index, std::int64_t count, bool reserve) {
    Statement& s = st(index);
    align(s);
    s.section = section_;
    s.placed = true;
    s.words = count;
    s.here = here_value(Half::None);
    s.half = Half::None;
    if (section_ == Section::Memory) {
      s.address = word_;
      bind_pending({word_, Half::None});
      for (std::int64_t k = 0; k < count; ++k) {
        const std::int64_t w = word_ + k;
        occupy_half(w, false, index, s);
        occupy_half(w, true, index, s);
        if (reserve && w < kMemoryWords) layout_.reserved[static_cast<size_t>(w)] = true;
        if (w >= kMemoryWords) {
          // The rest of the run is beyond memory too; note its end and stop.
          overflow(word_ + count - 1, s);
          break;
        }
      }
      word_ += count;
    } else if (section_ == Section::Tape) {
      s.address = tape_;
      bind_pending({tape_, Half::None});
      tape_ += count;
      if (tape_ > kTapeWordLimit)
        error(s, s.head_column, s.head_width, fmt::format("the tape is longer than {} words", kTapeWordLimit));
    } else {
      s.address = drum_;
      bind_pending({drum_, Half::None});
      for (std::int64_t k = 0; k < count; ++k) {
        const std::int64_t a = drum_ + k;
        if (a >= kDrumAddressLimit) {
          error(s, s.head_column, s.head_width,
                fmt::format("drum address 0o{:o} is beyond the largest drum address 0o{:o}", a, kDrumAddressLimit - 1));
          break;
        }
        if (!drum_used_.insert(a).second) {
          error(s, s.head_column, s.head_width, fmt::format("drum word 0o{:o} is already used", a));
          break;
        }
      }
      drum_ += count;
    }
  }

  void step(int index) {
    Statement& s = st(index);
    names_.set_line(s.line);
    remember_labels(index);
    switch (s.kind) {
      case Statement::Kind::Labels: return;
      case Statement::Kind::Printout:
      case Statement::Kind::Equ:
        s.here = here_value(Half::None);
        s.placed = true;
        return;
      case Statement::Kind::Order: {
        if (!in_memory(s, "an order")) return;
        if (s.pair_word) align(s);  // a .pair is a data word
        s.section = Section::Memory;
        s.placed = true;
        s.address = word_;
        s.half = right_next_ ? Half::Right : Half::Left;
        s.here = {word_, s.half};
        bind_pending(s.pair_word ? Value{word_, Half::None} : s.here);
        occupy_half(word_, right_next_, index, s);
        if (right_next_) ++word_;
        right_next_ = !right_next_;
        return;
      }
      case Statement::Kind::Word:
      case Statement::Kind::Addr:
      case Statement::Kind::Frac:
        place_words(index, static_cast<std::int64_t>(s.args.size()), false);
        return;
      case Statement::Kind::Scaled: place_words(index, 1, false); return;
      case Statement::Kind::Reserve: {
        Value n;
        if (!names_.evaluate_now(*s.args[0].expr, here_value(Half::None), n, ".reserve")) return;
        const std::int64_t limit = section_ == Section::Tape ? kTapeWordLimit : section_ == Section::Drum ? kDrumAddressLimit : kMemoryWords;
        if (n.number < 0 || n.number > limit) {
          error(s, s.args[0].column, s.args[0].width,
                fmt::format(".reserve {} is not a word count (expected 0 to {})", n.number, limit));
          return;
        }
        place_words(index, n.number, true);
        return;
      }
      case Statement::Kind::Left:
        if (!in_memory(s, ".left")) return;
        align(s);
        return;
      case Statement::Kind::Org: {
        if (!in_memory(s, ".org")) return;
        Value v;
        if (!names_.evaluate_now(*s.args[0].expr, here_value(Half::None), v, ".org")) return;
        if (v.number < 0 || v.number > kMemoryWords) {
          error(s, s.args[0].column, s.args[0].width,
                fmt::format(".org {} is outside memory (expected 0 to 1024; octal 0o0 to 0o2000)", v.number));
          return;
        }
        align(s);
        close_overflow();
        reported_overlap_ = false;
        word_ = v.number;
        right_next_ = false;
        return;
      }
      case Statement::Kind::Start:
        s.here = here_value(Half::None);
        s.placed = true;
        if (layout_.start_given) {
          error(s, s.head_column, s.head_width, "second .start (expected one)");
          return;
        }
        layout_.start_given = true;  // evaluated after the layout: it may name a later label
        return;
      case Statement::Kind::Tape:
        align(s);
        section_ = Section::Tape;
        return;
      case Statement::Kind::Drum: {
        Value v;
        if (!names_.evaluate_now(*s.args[0].expr, here_value(Half::None), v, ".drum")) return;
        if (v.number < 0 || v.number >= kDrumAddressLimit) {
          error(s, s.args[0].column, s.args[0].width,
                fmt::format("drum address {} is out of range (expected 0 to {})", v.number, kDrumAddressLimit - 1));
          return;
        }
        align(s);
        section_ = Section::Drum;
        drum_ = v.number;
        return;
      }
      case Statement::Kind::Memory: section_ = Section::Memory; return;
    }
  }

  Program& program_;
  Names& names_;
  Reporter& report_;
  Layout& layout_;
  Section section_ = Section::Memory;
  std::int64_t word_ = 0;
  bool right_next_ = false;
  std::int64_t tape_ = 0;
  std::int64_t drum_ = 0;
  std::set<std::int64_t> drum_used_;
  std::vector<int> pending_;
  std::string last_label_;
  bool overflowing_ = false;
  int overflow_statement_ = -1;
  std::string overflow_label_;
  std::int64_t overflow_last_ = 0;
  bool reported_overlap_ = false;
};

}  // namespace

void lay_out(Program& program, Names& names, Reporter& report, Layout& layout) {
  LayoutPass pass(program, names, report, layout);
  pass.run();
  layout.tape_words = 0;
  for (const Statement& s : program.statements)
    if (s.placed && s.section == Section::Tape) layout.tape_words = std::max(layout.tape_words, s.address + s.words);
}

}  // namespace maniac::assembly
