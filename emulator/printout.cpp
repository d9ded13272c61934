#include "emulator/printout.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "emulator/files/text_lines.hpp"

namespace maniac {

namespace {

struct Token {
  std::string text;
  int column = 0;  // 0-based within the text
};

std::vector<Token> words_of(const std::string& text) {
  std::vector<Token> out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == ' ' || text[i] == '\t') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    out.push_back({text.substr(start, i - start), static_cast<int>(start)});
  }
  return out;
}

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '.')) return false;
  return true;
}

bool parse_int(const std::string& s, int& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data() + (s.size() > 1 && s[0] == '+' ? 1 : 0), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

const char* role_name(PrintoutShape::Role r) {
  switch (r) {
    case PrintoutShape::Role::Cycle: return "cycle";
    case PrintoutShape::Role::Stop: return "stop";
    case PrintoutShape::Role::Dump: return "dump";
  }
  return "?";
}

const char* kGrammar = "ROLE TAG NAME:SCALE ... [from N] [-- note]; ROLE cycle, stop or dump; TAG a word or - for none";

}  // namespace

PrintoutShape parse_printout_shape(const std::string& text, const Location& where) {
  try {
    return read_printout_shape(text);
  } catch (const PrintoutSyntaxError& e) {
    Location at = where;
    if (at.column > 0) at.column += e.column;
    throw InputError(at, e.what, e.expected);
  }
}

PrintoutShape read_printout_shape(const std::string& text) {
  const auto fail = [&](int column, const std::string& what) -> PrintoutShape { throw PrintoutSyntaxError{column, what, kGrammar}; };
  if (const std::size_t semi = text.find(';'); semi != std::string::npos)
    return fail(static_cast<int>(semi), "a ';' in a printout declaration (it starts a comment in the image)");
  std::string body = text, note;
  if (const std::size_t dash = text.find("--"); dash != std::string::npos) {
    body = text.substr(0, dash);
    note = text.substr(dash + 2);
    note.erase(0, note.find_first_not_of(" \t"));
    note.erase(note.find_last_not_of(" \t") + 1);
  }
  const std::vector<Token> w = words_of(body);
  PrintoutShape s;
  s.note = note;
  if (w.empty()) return fail(0, "an empty printout declaration");
  if (w[0].text == "cycle") s.role = PrintoutShape::Role::Cycle;
  else if (w[0].text == "stop") s.role = PrintoutShape::Role::Stop;
  else if (w[0].text == "dump") s.role = PrintoutShape::Role::Dump;
  else return fail(w[0].column, fmt::format("'{}' is no role of a printout line", w[0].text));
  if (w.size() < 2) return fail(static_cast<int>(body.size()), "a printout declaration names its line's tag (or - for none)");
  Word dummy = 0;
  if (w[1].text != "-" && (w[1].text.find(':') != std::string::npos || parse_octal_word(w[1].text, dummy)))
    return fail(w[1].column, fmt::format("'{}' cannot be a tag: a tag is a word that is not a printed word", w[1].text));
  if (w[1].text != "-") s.tag = w[1].text;
  std::size_t i = 2;
  for (; i < w.size() && w[i].text != "from"; ++i) {
    const std::size_t colon = w[i].text.find(':');
    int scale = 0;
    if (colon == std::string::npos || !is_name(w[i].text.substr(0, colon)) || !parse_int(w[i].text.substr(colon + 1), scale))
      return fail(w[i].column, fmt::format("'{}' is not NAME:SCALE (E1:18 is a word times 2^18)", w[i].text));
    if (scale < -80 || scale > 80) return fail(w[i].column, fmt::format("the scale {} is beyond 2^-80 .. 2^80", scale));
    s.fields.push_back({w[i].text.substr(0, colon), scale});
  }
  if (i < w.size()) {
    if (s.role != PrintoutShape::Role::Cycle) return fail(w[i].column, "only a cycle line has a first cycle (from N)");
    if (i + 2 != w.size() || !parse_int(w[i + 1].text, s.first_cycle) || s.first_cycle < 0)
      return fail(w[i].column, "expected 'from N', N the first line's cycle (0 or more), and nothing after it but a note");
  }
  if (s.fields.empty() && s.role != PrintoutShape::Role::Stop) return fail(static_cast<int>(body.size()), "a cycle or dump line has at least one field");
  if (s.tag.empty() && s.role == PrintoutShape::Role::Stop) return fail(w[1].column, "a stop line has a tag: it is how the printout says the run stopped");
  return s;
}

std::string format_printout_shape(const PrintoutShape& s) {
  std::string out = fmt::format("{} {}", role_name(s.role), s.tag.empty() ? "-" : s.tag);
  for (const PrintoutField& f : s.fields) out += fmt::format(" {}:{}", f.name, f.scale);
  if (s.role == PrintoutShape::Role::Cycle && s.first_cycle != 0) out += fmt::format(" from {}", s.first_cycle);
  if (!s.note.empty()) out += " -- " + s.note;
  return out;
}

std::string printout_conflict(const std::vector<PrintoutShape>& shapes) {
  int cycles = 0;
  for (const PrintoutShape& s : shapes) cycles += s.role == PrintoutShape::Role::Cycle;
  if (cycles > 1) return "more than one cycle line is declared";
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t k = i + 1; k < shapes.size(); ++k) {
      const PrintoutShape &a = shapes[i], &b = shapes[k];
      // A dump's tag line has no words; its rows are untagged.
      const std::size_t wa = a.role == PrintoutShape::Role::Dump && !a.tag.empty() ? 0 : a.fields.size();
      const std::size_t wb = b.role == PrintoutShape::Role::Dump && !b.tag.empty() ? 0 : b.fields.size();
      if (a.tag == b.tag && wa == wb && !(a.tag.empty() && a.role != b.role))
        return fmt::format("'{}' and '{}' declare the same line", format_printout_shape(a), format_printout_shape(b));
    }
  return {};
}

DecodedPrintout decode_printout(const std::vector<PrintoutShape>& shapes, const std::string& text, const std::string& file,
                                int unmarked_dump_rows) {
  DecodedPrintout out;
  out.shapes = shapes;
  int unmarked = -1;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (shapes[i].role == PrintoutShape::Role::Cycle) out.cycle_shape = static_cast<int>(i);
    if (shapes[i].role == PrintoutShape::Role::Dump && shapes[i].tag.empty()) unmarked = static_cast<int>(i);
  }
  if (shapes.empty()) throw InputError({file, 0, 0}, "the program declares no printout lines", "a .printout directive in its source");
  if (const std::string clash = printout_conflict(shapes); !clash.empty()) throw InputError({file, 0, 0}, "the program's printout declarations clash: " + clash);
  if (unmarked < 0 && unmarked_dump_rows > 0)
    throw InputError({file, 0, 0}, "the program marks its dumps: it has no unmarked dump to count rows of");

  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  // The unmarked dump is the last rows untagged lines.
  std::size_t dump_from = lines.size();
  if (unmarked >= 0 && unmarked_dump_rows > 0) {
    int left = unmarked_dump_rows;
    while (dump_from > 0 && left > 0) {
      const std::vector<Token> w = words_of(lines[--dump_from]);
      Word x = 0;
      if (w.empty()) continue;
      if (!parse_octal_word(w[0].text, x))
        throw InputError({file, static_cast<int>(dump_from) + 1, w[0].column + 1},
                         fmt::format("the last {} lines should be the dump, but this one has the tag '{}'", unmarked_dump_rows, w[0].text));
      --left;
    }
    if (left > 0) throw InputError({file, 0, 0}, fmt::format("the printout has fewer than {} lines for the dump", unmarked_dump_rows));
  }

  int in_dump = -1;  // a tagged dump's rows follow
  bool unmarked_open = false;
  int next_cycle = out.cycle_shape >= 0 ? shapes[static_cast<std::size_t>(out.cycle_shape)].first_cycle : 0;
  const auto read_row = [&](const std::vector<Token>& w, std::size_t from, const PrintoutShape& s, int lineno) {
    DecodedPrintout::Row row;
    row.line = lineno;
    for (std::size_t k = 0; k < s.fields.size(); ++k) {
      Word word = 0;
      if (!parse_octal_word(w[from + k].text, word))
        throw InputError({file, lineno, w[from + k].column + 1}, fmt::format("'{}' is not a printed word", w[from + k].text),
                         "14 octal digits");
      row.values.push_back(std::ldexp(to_fraction(word), s.fields[k].scale));
    }
    return row;
  };
  const auto expected = [&] {
    std::string e;
    for (const PrintoutShape& s : shapes) e += (e.empty() ? "" : "; ") + format_printout_shape(s);
    return "a line the program declares: " + e;
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int lineno = static_cast<int>(i) + 1;
    const std::vector<Token> w = words_of(lines[i]);
    if (w.empty()) continue;
    Word first = 0;
    const bool tagged = !parse_octal_word(w[0].text, first);
    if (!tagged) {
      int shape = -1;
      if (i >= dump_from) shape = unmarked;
      else if (in_dump >= 0) shape = in_dump;
      else if (out.cycle_shape >= 0 && shapes[static_cast<std::size_t>(out.cycle_shape)].tag.empty()) shape = out.cycle_shape;
      if (shape < 0 || shapes[static_cast<std::size_t>(shape)].fields.size() != w.size())
        throw InputError({file, lineno, 1}, fmt::format("a line of {} words matches no line the program declares here", w.size()), expected());
      const PrintoutShape& s = shapes[static_cast<std::size_t>(shape)];
      if (s.role == PrintoutShape::Role::Cycle) {
        out.cycles.push_back({next_cycle++, read_row(w, 0, s, lineno)});
      } else {
        // A tagged dump was opened by its tag line; the unmarked one opens at its first row.
        if (i >= dump_from && !unmarked_open) {
          out.dumps.push_back({static_cast<std::size_t>(shape), out.cycles.empty() ? -1 : out.cycles.back().cycle, {}});
          unmarked_open = true;
        }
        out.dumps.back().rows.push_back(read_row(w, 0, s, lineno));
      }
      continue;
    }
    int shape = -1;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const PrintoutShape& s = shapes[k];
      const std::size_t words = s.role == PrintoutShape::Role::Dump ? 0 : s.fields.size();
      if (s.tag == w[0].text && words + 1 == w.size()) shape = static_cast<int>(k);
    }
    if (shape < 0 || i >= dump_from)
      throw InputError({file, lineno, w[0].column + 1}, fmt::format("a line '{}' of {} words matches no line the program declares", w[0].text, w.size() - 1),
                       expected());
    const PrintoutShape& s = shapes[static_cast<std::size_t>(shape)];
    in_dump = -1;
    switch (s.role) {
      case PrintoutShape::Role::Cycle: out.cycles.push_back({next_cycle++, read_row(w, 1, s, lineno)}); break;
      case PrintoutShape::Role::Stop: out.stops.push_back({static_cast<std::size_t>(shape), read_row(w, 1, s, lineno)}); break;
      case PrintoutShape::Role::Dump:
        out.dumps.push_back({static_cast<std::size_t>(shape), out.cycles.empty() ? -1 : out.cycles.back().cycle, {}});
        in_dump = shape;
        break;
    }
  }
  return out;
}

namespace {

// A value for a table: whole numbers as such, the rest to 10 significant digits.
std::string show(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{:.0f}", v);
  return fmt::format("{:.10g}", v);
}

void table(std::string& out, const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(head.size());
  for (std::size_t c = 0; c < head.size(); ++c) width[c] = head[c].size();
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size() && c < width.size(); ++c) width[c] = std::max(width[c], r[c].size());
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string l;
    for (std::size_t c = 0; c < cells.size(); ++c) l += (c ? "  " : "") + std::string(width[c] - cells[c].size(), ' ') + cells[c];
    out += l + "\n";
  };
  line(head);
  for (const auto& r : rows) line(r);
}

}  // namespace

std::string format_decoded_printout(const DecodedPrintout& p) {
  std::string out;
  if (p.cycle_shape >= 0) {
    const PrintoutShape& s = p.shapes[static_cast<std::size_t>(p.cycle_shape)];
    std::vector<std::string> head = {"cycle"};
    for (const PrintoutField& f : s.fields) head.push_back(f.name);
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : p.cycles) {
      std::vector<std::string> r = {std::to_string(c.cycle)};
      for (double v : c.row.values) r.push_back(show(v));
      rows.push_back(std::move(r));
    }
    out += fmt::format("# {} cycle lines ({}{})\n", p.cycles.size(), format_printout_shape(s), s.note.empty() ? "" : "");
    table(out, head, rows);
  }
  for (const auto& d : p.dumps) {
    const PrintoutShape& s = p.shapes[d.shape];
    out += fmt::format("\n# dump after cycle {}: {} rows ({})\n", d.after_cycle, d.rows.size(), format_printout_shape(s));
    std::vector<std::string> head = {"row"};
    for (const PrintoutField& f : s.fields) head.push_back(f.name);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 0; k < d.rows.size(); ++k) {
      std::vector<std::string> r = {std::to_string(k)};
      for (double v : d.rows[k].values) r.push_back(show(v));
      rows.push_back(std::move(r));
    }
    table(out, head, rows);
  }
  for (const auto& st : p.stops) {
    const PrintoutShape& s = p.shapes[st.shape];
    std::string fields;
    for (std::size_t k = 0; k < s.fields.size(); ++k) fields += fmt::format(" {} = {}", s.fields[k].name, show(st.row.values[k]));
    out += fmt::format("\n# stop '{}' (printout line {}):{}{}\n", s.tag, st.row.line, fields, s.note.empty() ? "" : "; " + s.note);
  }
  return out;
}

}  // namespace maniac
