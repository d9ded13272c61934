#include "asm/listing.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "emulator/files/text_lines.hpp"

namespace maniac::assembly {

namespace {

std::string location_text(const ListingRow& r) {
  if (!r.located) return "";
  switch (r.section) {
    case Section::Memory: return octal(static_cast<std::uint64_t>(r.address), 4);
    case Section::Tape: return "T" + octal(static_cast<std::uint64_t>(r.address), 5);
    case Section::Drum: return "D" + octal(static_cast<std::uint64_t>(r.address), 6);
  }
  return "";
}

std::string value_text(std::int64_t v) {
  if (v >= 0 && v < 8) return fmt::format("= {}", v);
  if (v < 0) return fmt::format("= {}", v);
  return fmt::format("= {} (0o{:o})", v, v);
}

std::string contents_text(const ListingRow& r) {
  switch (r.content) {
    case ListingRow::Content::Nothing: return "";
    case ListingRow::Content::Order: return fmt::format("{:03o} {:04o}", r.order.code, r.order.address);
    case ListingRow::Content::Word: return octal_word(r.word);
    case ListingRow::Content::Value: return value_text(r.value);
  }
  return "";
}

std::string place(const Assembly& a, int line) {
  if (line < 0 || static_cast<size_t>(line) >= a.program.lines.size()) return "?";
  const LogicalLine& l = a.program.lines[static_cast<size_t>(line)];
  return fmt::format("{}:{}", a.program.files[static_cast<size_t>(l.origin.file)].name, l.origin.line);
}

std::string symbol_value(const SymbolInfo& s) {
  if (s.kind == SymbolInfo::Kind::Label) {
    if (!s.placed) return "";
    switch (s.section) {
      case Section::Memory: return octal(static_cast<std::uint64_t>(s.value.number), 4);
      case Section::Tape: return "T" + octal(static_cast<std::uint64_t>(s.value.number), 5);
      case Section::Drum: return "D" + octal(static_cast<std::uint64_t>(s.value.number), 6);
    }
  }
  if (s.state != SymbolInfo::State::Done) return "";
  return value_text(s.value.number).substr(2);
}

// Where a name was used, as the programmer sees it: inside a macro
// expansion, the line of the outermost call.
std::string place_of_use(const Assembly& a, int line) {
  if (line < 0 || static_cast<size_t>(line) >= a.program.lines.size()) return "?";
  const LogicalLine& l = a.program.lines[static_cast<size_t>(line)];
  if (l.expansion < 0) return place(a, line);
  const Expansion* x = &a.program.expansions[static_cast<size_t>(l.expansion)];
  for (int depth = 0; x->parent >= 0 && depth < 64; ++depth) x = &a.program.expansions[static_cast<size_t>(x->parent)];
  return fmt::format("{}:{}", a.program.files[static_cast<size_t>(x->call.file)].name, x->call.line);
}

}  // namespace

std::string format_memory_map(const Assembly& a) {
  std::string out = "; memory map\n";
  int used = 0, reserved = 0;
  std::array<bool, kMemoryWords> taken{};
  for (size_t w = 0; w < kMemoryWords; ++w) {
    taken[w] = a.layout.owner[2 * w] != -1 || a.layout.owner[2 * w + 1] != -1;
    if (taken[w]) ++used;
    if (a.layout.reserved[w]) ++reserved;
  }
  size_t best_start = 0, best_length = 0;
  std::string ranges;
  for (size_t w = 0; w < kMemoryWords;) {
    size_t end = w;
    while (end < kMemoryWords && taken[end] == taken[w]) ++end;
    ranges += fmt::format(";   {}-{} {} ({} word{})\n", octal(w, 4), octal(end - 1, 4), taken[w] ? "used" : "free",
                          end - w, end - w == 1 ? "" : "s");
    if (!taken[w] && end - w > best_length) {
      best_start = w;
      best_length = end - w;
    }
    w = end;
  }
  out += fmt::format(";   words used {} ({} reserved), free {}, of {}\n", used, reserved, kMemoryWords - used, kMemoryWords);
  if (best_length > 0)
    out += fmt::format(";   largest free block {}-{} ({} words)\n", octal(best_start, 4),
                       octal(best_start + best_length - 1, 4), best_length);
  else
    out += ";   largest free block none (memory is full)\n";
  out += ranges;
  if (a.encoded.has_tape) out += fmt::format("; tape: {} words\n", a.encoded.tape.size());
  if (a.encoded.has_drum) {
    if (a.encoded.drum.empty()) {
      out += "; drum: 0 words\n";
    } else {
      out += fmt::format("; drum: {} word(s), addresses {}-{}\n", a.encoded.drum.size(),
                         octal(static_cast<std::uint64_t>(a.encoded.drum.begin()->first), 6),
                         octal(static_cast<std::uint64_t>(a.encoded.drum.rbegin()->first), 6));
    }
  }
  return out;
}

std::string format_listing(const Assembly& a, bool cross_reference) {
  const Program& p = a.program;
  std::string out = fmt::format("; maniac assembly listing of {}\n", p.files.empty() ? "" : p.files[0].name);
  out += "; LINE  LOC      H  CONTENTS        SOURCE\n";
  int file = 0;
  for (size_t i = 0; i < p.lines.size(); ++i) {
    const LogicalLine& l = p.lines[i];
    if (l.expansion < 0 && l.origin.file != file) {
      file = l.origin.file;
      out += fmt::format("; file {}\n", p.files[static_cast<size_t>(file)].name);
    }
    const std::string number = l.expansion >= 0 ? fmt::format("+{}", l.origin.line) : fmt::format("{}", l.origin.line);
    const auto& rows = a.encoded.rows.size() > i ? a.encoded.rows[i] : std::vector<ListingRow>{};
    bool first = true;
    // A pad row goes before the line that caused it, unless it pads the end.
    auto row_text = [&](const ListingRow& r, bool with_source) {
      std::string text = fmt::format("{:>6}  {:<7}  {}  {:<14}  {}", with_source ? number : "", location_text(r),
                                     r.half == Half::None || r.content == ListingRow::Content::Value ? ' ' : half_letter(r.half),
                                     contents_text(r), with_source ? l.text : (r.pad ? "(pad)" : ""));
      while (!text.empty() && text.back() == ' ') text.pop_back();
      return text + '\n';
    };
    std::string pads;
    for (const ListingRow& r : rows) {
      if (r.pad) {
        pads += row_text(r, false);
        continue;
      }
      out += pads;
      pads.clear();
      out += row_text(r, first);
      first = false;
    }
    if (first) {
      std::string text = fmt::format("{:>6}  {:<7}  {}  {:<14}  {}", number, "", ' ', "", l.text);
      while (!text.empty() && text.back() == ' ') text.pop_back();
      out += pads;
      pads.clear();
      out += text + '\n';
    }
    out += pads;
  }

  // Symbols, alphabetically; undefined names are those used but never defined.
  struct Entry {
    std::string name;
    std::string value;
    char half = ' ';
    std::string kind;
    std::string defined;
    std::string note;
    std::vector<int> uses;
  };
  std::vector<Entry> entries;
  for (const SymbolInfo& s : p.symbols) {
    Entry e;
    e.name = s.name;
    e.value = symbol_value(s);
    e.half = s.kind == SymbolInfo::Kind::Label && s.placed && s.value.half != Half::None ? half_letter(s.value.half) : ' ';
    if (s.kind == SymbolInfo::Kind::Equ && s.state == SymbolInfo::State::Done && s.value.half != Half::None)
      e.half = half_letter(s.value.half);
    e.kind = s.kind == SymbolInfo::Kind::Label
                 ? (s.section == Section::Memory ? "label" : s.section == Section::Tape ? "tape" : "drum")
                 : "equ";
    e.defined = place(a, s.line);
    for (int r : s.redefinitions) e.note += (e.note.empty() ? "redefined at " : ", ") + place(a, r);
    e.uses = s.references;
    entries.push_back(std::move(e));
  }
  for (const auto& [name, uses] : p.undefined) {
    Entry e;
    e.name = name;
    e.kind = "?";
    e.defined = "undefined";
    e.uses = uses;
    entries.push_back(std::move(e));
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) { return x.name < y.name; });
  out += fmt::format(";\n; symbols ({})\n; NAME                VALUE        H  KIND   DEFINED\n", entries.size());
  for (const Entry& e : entries) {
    std::string text =
        fmt::format(";   {:<18}  {:<11}  {}  {:<5}  {}  {}", e.name, e.value, e.half, e.kind, e.defined, e.note);
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + '\n';
  }
  if (cross_reference) {
    out += ";\n; cross-reference: where each name is used\n";
    for (const Entry& e : entries) {
      std::string uses;
      std::vector<int> sorted = e.uses;
      std::sort(sorted.begin(), sorted.end());
      std::string last;
      for (int u : sorted) {
        const std::string at = place_of_use(a, u);
        if (at != last) uses += " " + at;
        last = at;
      }
      out += fmt::format(";   {:<18} {}\n", e.name, uses.empty() ? " (not used)" : uses);
    }
  }
  out += ";\n" + format_memory_map(a);
  return out;
}

}  // namespace maniac::assembly
