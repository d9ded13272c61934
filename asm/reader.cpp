#include "asm/reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "asm/notation.hpp"
#include "emulator/printout.hpp"

namespace maniac::assembly {

const HalfPair* find_half_pair(std::string_view name) {
  for (const HalfPair& p : kHalfPairs) {
    if (p.name.size() != name.size()) continue;
    bool same = true;
    for (size_t i = 0; i < name.size() && same; ++i)
      same = std::toupper(static_cast<unsigned char>(name[i])) == p.name[i];
    if (same) return &p;
  }
  return nullptr;
}

namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

struct Macro {
  std::string name;
  std::vector<std::string> parameters;
  struct BodyLine {
    Origin origin;
    std::string text;
  };
  std::vector<BodyLine> body;
  int line = -1;  // the .macro line
};

struct Directive {
  std::string_view name;
  Statement::Kind kind;
};
constexpr Directive kDirectives[] = {
    {".word", Statement::Kind::Word},       {".frac", Statement::Kind::Frac},     {".scaled", Statement::Kind::Scaled},
    {".addr", Statement::Kind::Addr},       {".reserve", Statement::Kind::Reserve}, {".org", Statement::Kind::Org},
    {".left", Statement::Kind::Left},       {".start", Statement::Kind::Start},   {".tape", Statement::Kind::Tape},
    {".drum", Statement::Kind::Drum},       {".memory", Statement::Kind::Memory}, {".equ", Statement::Kind::Equ},
    {".printout", Statement::Kind::Printout},
};

class Reader {
 public:
  Reader(const FileReader& files, Program& program, Reporter& report)
      : files_(files), program_(program), report_(report) {}

  void read_file(int file, int depth) {
    // Copy: reading may add files, and with them move this one's lines.
    const std::vector<std::string> lines = program_.files[static_cast<size_t>(file)].lines;
    for (size_t i = 0; i < lines.size(); ++i) {
      LogicalLine line;
      line.text = lines[i];
      line.origin = {file, static_cast<int>(i) + 1};
      process(std::move(line), depth, 0);
    }
  }

  void finish() {
    for (const Condition& c : conditions_)
      error(c.line, first_non_blank(line(c.line).text), 3, ".if without .endif");
    conditions_.clear();
    if (defining_) {
      const LogicalLine& l = program_.lines[static_cast<size_t>(macro_.line)];
      report_.error(l, first_non_blank(l.text), 6, fmt::format("macro {} has no .endm", macro_.name));
      defining_ = false;
    }
  }

 private:
  static int first_non_blank(std::string_view s) {
    int i = 0;
    while (static_cast<size_t>(i) < s.size() && blank(s[static_cast<size_t>(i)])) ++i;
    return i;
  }

  const LogicalLine& line(int index) const { return program_.lines[static_cast<size_t>(index)]; }
  void error(int li, int column, int width, std::string message) {
    report_.error(line(li), column, width, std::move(message));
  }
  std::string where(int li, int column) const {
    const LogicalLine& l = line(li);
    const SourceFile& f = program_.files[static_cast<size_t>(l.origin.file)];
    return fmt::format("{}:{}:{}", f.name, l.origin.line, l.origin_column(column) + 1);
  }

  // A file's own line must be short and printable; macro text was checked
  // when its lines were read.
  bool check_characters(int li) {
    const std::string& text = line(li).text;
    if (text.size() > kMaxLineLength) {
      error(li, static_cast<int>(kMaxLineLength), static_cast<int>(text.size() - kMaxLineLength),
            fmt::format("line is {} characters long (expected at most {})", text.size(), kMaxLineLength));
      return false;
    }
    const size_t code_end = code_part(text).size();
    for (size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if ((c < 0x20 && c != '\t') || c == 0x7f) {
        error(li, static_cast<int>(i), 1, fmt::format("control character 0x{:02x} (expected printable text)", c));
        return false;
      }
      if (c >= 0x80 && i < code_end) {
        error(li, static_cast<int>(i), 1,
              fmt::format("character 0x{:02x} outside a comment (expected ASCII; other characters only in comments)", c));
        return false;
      }
    }
    return true;
  }

  void process(LogicalLine&& logical, int include_depth, int expansion_depth) {
    if (report_.full()) {
      report_.stopped();  // the reporter says so once, at the end
      return;
    }
    if (program_.lines.size() >= kMaxLogicalLines) {
      if (!too_long_) {
        too_long_ = true;
        const int li = static_cast<int>(program_.lines.size()) - 1;
        error(li, 0, 1,
              fmt::format("the program is over {} lines with its macros expanded; assembly stopped here "
                          "(a macro that calls macros many times over?)",
                          kMaxLogicalLines));
      }
      return;
    }
    const int li = static_cast<int>(program_.lines.size());
    logical.index = li;
    program_.lines.push_back(std::move(logical));
    if (line(li).expansion < 0 && !check_characters(li)) return;
    const std::string text = line(li).text;  // a copy: processing may add lines
    const std::string_view code = code_part(text);
    try {
      if (defining_) {
        collect_macro_line(li, code);
        return;
      }
      if (conditional(li, code)) return;
      statement(li, code, include_depth, expansion_depth);
    } catch (const SyntaxError& e) {
      error(li, e.column, e.width, e.message);
    }
  }

  // Conditional assembly: `.if EXPR`, `.else`, `.endif`, nested. EXPR is
  // worked out as its line is read, from numbers and the .equ names defined
  // above it (labels are placed later); not zero assembles what follows. In a
  // macro's body it is worked out at each expansion, with the arguments in.
  // True: the line was the reader's (a directive, or a line not assembled).
  struct Condition {
    int line;
    bool outer;     // the enclosing branch is assembled
    bool was_true;  // the .if's value
    bool taking;    // this branch is assembled
    bool seen_else;
  };
  std::vector<Condition> conditions_;
  bool taking() const { return conditions_.empty() || conditions_.back().taking; }

  // The names of an .if: .equ names whose values need nothing read later.
  class ReadTimeNames : public NameResolver {
   public:
    explicit ReadTimeNames(Program& p) : program_(p) {}
    Lookup resolve(const std::string& name, const Expr&, Value& out) override {
      SymbolInfo* s = program_.find(name);
      // Not defined yet (perhaps below), or a label: neither has a value while the lines are read.
      if (s == nullptr || s->kind != SymbolInfo::Kind::Equ || depth_ > 64) return Lookup::NotYet;
      ++depth_;
      const EvalResult r = evaluate(*program_.statements[static_cast<size_t>(s->statement)].args[0].expr, *this, {});
      --depth_;
      if (r.status != EvalStatus::Ok) return r.status == EvalStatus::NotYet ? Lookup::NotYet : Lookup::Failed;
      out = r.value;
      return Lookup::Found;
    }

   private:
    Program& program_;
    int depth_ = 0;
  };

  bool conditional(int li, std::string_view code) {
    const int start = first_non_blank(code);
    std::string_view rest = code.substr(static_cast<size_t>(start));
    while (!rest.empty() && blank(rest.back())) rest.remove_suffix(1);
    size_t w = 0;
    while (w < rest.size() && !blank(rest[w])) ++w;
    const std::string_view word = rest.substr(0, w);
    if (word == ".if") {
      Condition c{li, taking(), false, false, false};
      // A bad .if still opens its block (not taken), so its .endif is not a second error.
      conditions_.push_back(c);
      if (c.outer) {
        const int args_column = start + static_cast<int>(w);
        const std::vector<Token> tokens = lex(rest.substr(w), args_column);
        size_t pos = 0;
        if (tokens[0].kind == Tok::End) throw SyntaxError{args_column, 1, ".if needs a value (.if NAME, .if N - 2)"};
        ExpressionParser parser(tokens, pos);
        const ExprPtr e = parser.expression();
        if (tokens[pos].kind != Tok::End)
          throw SyntaxError{tokens[pos].column, tokens[pos].width, fmt::format("unexpected {} after the value of .if", show(tokens[pos]))};
        ReadTimeNames names(program_);
        const EvalResult r = evaluate(*e, names, {});
        if (r.status == EvalStatus::NotYet)
          throw SyntaxError{e->column, e->width,
                            fmt::format(".if needs a value known where it is read ('{}' is not an .equ defined above: "
                                        "expected numbers and .equ names defined above, not labels)", r.pending_name)};
        if (r.status == EvalStatus::Error) {
          if (r.error) throw SyntaxError{r.error->column, r.error->width, r.error->message};
          return true;
        }
        conditions_.back().was_true = r.value.number != 0;
        conditions_.back().taking = r.value.number != 0;
      }
      return true;
    }
    if (word == ".else" || word == ".endif") {
      if (conditions_.empty()) throw SyntaxError{start, static_cast<int>(w), fmt::format("{} without .if", word)};
      Condition& c = conditions_.back();
      if (word == ".endif") conditions_.pop_back();
      const size_t text = rest.find_first_not_of(" \t", w);
      if (text != std::string_view::npos)
        throw SyntaxError{start + static_cast<int>(text), static_cast<int>(rest.size() - text), fmt::format("unexpected text after {}", word)};
      if (word == ".endif") return true;
      if (c.seen_else) throw SyntaxError{start, static_cast<int>(w), fmt::format(".else twice (the first for the .if at {})", where(c.line, 0))};
      c.seen_else = true;
      c.taking = c.outer && !c.was_true;
      return true;
    }
    return !taking();  // a line of a branch not taken: read, not assembled
  }

  void collect_macro_line(int li, std::string_view code) {
    const int start = first_non_blank(code);
    const std::string_view rest = code.substr(static_cast<size_t>(start));
    auto word_is = [&](std::string_view w) {
      return rest.size() >= w.size() && rest.substr(0, w.size()) == w &&
             (rest.size() == w.size() || blank(rest[w.size()]));
    };
    if (word_is(".endm")) {
      if (rest.find_first_not_of(" \t", 5) != std::string_view::npos)
        error(li, start + 5 + first_non_blank(rest.substr(5)), 1, "unexpected text after .endm");
      defining_ = false;
      macros_[macro_.name] = std::move(macro_);
      macro_ = {};
      return;
    }
    if (word_is(".macro")) {
      error(li, start, 6, fmt::format("macro definition inside macro {} (expected .endm first)", macro_.name));
      return;
    }
    macro_.body.push_back({line(li).origin, line(li).text});
  }

  // Labels at the front of a statement: name ':'.
  std::vector<LabelDef> labels(int li, std::string_view code, size_t& pos) {
    std::vector<LabelDef> found;
    for (;;) {
      size_t i = pos;
      while (i < code.size() && blank(code[i])) ++i;
      const size_t start = i;
      if (i < code.size() && code[i] == '@') ++i;
      if (i >= code.size() || !identifier_start(code[i])) break;
      while (i < code.size() && identifier_char(code[i])) ++i;
      if (i >= code.size() || code[i] != ':') break;
      LabelDef l{std::string(code.substr(start, i - start)), static_cast<int>(start), static_cast<int>(i - start)};
      pos = i + 1;
      if (l.name[0] == '@' && line(li).expansion < 0) {
        error(li, l.column, l.width, fmt::format("local label {} outside a macro (expected a plain name)", l.name));
        continue;
      }
      found.push_back(std::move(l));
    }
    return found;
  }

  void define(int li, const std::string& name, int column, int width, SymbolInfo::Kind kind, int statement) {
    if (SymbolInfo* old = program_.find(name)) {
      error(li, column, width,
            fmt::format("duplicate symbol '{}' (first defined at {})", shown_name(name), where(old->line, old->column)));
      old->redefinitions.push_back(li);
      return;
    }
    SymbolInfo s;
    s.name = name;
    s.kind = kind;
    s.statement = statement;
    s.line = li;
    s.column = column;
    s.width = width;
    program_.symbol_index[name] = static_cast<int>(program_.symbols.size());
    program_.symbols.push_back(std::move(s));
  }

  int add_statement(Statement&& s) {
    program_.statements.push_back(std::move(s));
    return static_cast<int>(program_.statements.size()) - 1;
  }

  void statement(int li, std::string_view code, int include_depth, int expansion_depth) {
    size_t pos = 0;
    std::vector<LabelDef> found = labels(li, code, pos);
    while (pos < code.size() && blank(code[pos])) ++pos;
    size_t end = code.size();
    while (end > pos && blank(code[end - 1])) --end;
    const std::string_view rest = code.substr(pos, end - pos);
    const int column = static_cast<int>(pos);

    auto labels_only = [&] {
      if (found.empty()) return;
      Statement s;
      s.kind = Statement::Kind::Labels;
      s.line = li;
      s.labels = std::move(found);
      found.clear();
      const int index = add_statement(std::move(s));
      for (const LabelDef& l : program_.statements[static_cast<size_t>(index)].labels)
        define(li, l.name, l.column, l.width, SymbolInfo::Kind::Label, index);
    };
    auto no_labels_here = [&](std::string_view what) {
      for (const LabelDef& l : found)
        error(li, l.column, l.width, fmt::format("a label cannot be put on {} (put it on its own line)", what));
      found.clear();
    };

    if (rest.empty()) {
      labels_only();
      return;
    }
    if (rest[0] == '.' && rest.size() > 1 && identifier_start(rest[1])) {
      size_t n = 1;
      while (n < rest.size() && identifier_char(rest[n])) ++n;
      const std::string_view name = rest.substr(0, n);
      const std::string_view args = rest.substr(n);
      const int args_column = column + static_cast<int>(n);
      if (name == ".include") {
        no_labels_here(".include");
        include(li, column, args, args_column, include_depth, expansion_depth);
        return;
      }
      if (name == ".macro") {
        no_labels_here(".macro");
        begin_macro(li, column, args, args_column);
        return;
      }
      if (name == ".endm") {
        error(li, column, 5, ".endm without .macro");
        return;
      }
      if (name == ".pair") {
        labels_only();
        order_pair(li, code, column, args, args_column, include_depth, expansion_depth);
        return;
      }
      for (const Directive& d : kDirectives) {
        if (d.name != name) continue;
        if (d.kind == Statement::Kind::Equ) no_labels_here(".equ");
        if (d.kind == Statement::Kind::Printout) no_labels_here(".printout");
        directive(li, d.kind, column, static_cast<int>(n), args, args_column, std::move(found));
        return;
      }
      error(li, column, static_cast<int>(n), fmt::format("unknown directive '{}'", name));
      return;
    }
    // Stallings' notation first: LOAD M(x) begins with a mnemonic but is not one.
    if (const NotationMatch st = match_stallings(rest); st.order != nullptr) {
      const std::string_view operand = st.has_operand ? rest.substr(st.operand_begin, st.operand_end - st.operand_begin) : std::string_view();
      order_statement(li, st.order, nullptr, column, static_cast<int>(rest.size()), operand,
                      column + static_cast<int>(st.has_operand ? st.operand_begin : rest.size()), std::move(found), true,
                      st.order->stallings.find(':') != std::string_view::npos);
      return;
    }
    // A mnemonic, a half pair or a macro name, ended by a blank or the line's end.
    size_t w = 0;
    while (w < rest.size() && identifier_char(rest[w])) ++w;
    const std::string_view word = rest.substr(0, w);
    const bool whole_word = w > 0 && (w == rest.size() || blank(rest[w]));
    if (whole_word) {
      const OrderInfo* order = find_mnemonic(word);
      const HalfPair* pair = order ? nullptr : find_half_pair(word);
      if (order || pair) {
        order_statement(li, order, pair, column, static_cast<int>(w), rest.substr(w), column + static_cast<int>(w),
                        std::move(found));
        return;
      }
      if (const auto m = macros_.find(std::string(word)); m != macros_.end()) {
        labels_only();
        expand(li, m->second, column, static_cast<int>(w), rest.substr(w), column + static_cast<int>(w), include_depth,
               expansion_depth);
        return;
      }
    }
    const NotationMatch match = match_notation(rest);
    if (match.order != nullptr) {
      std::string_view operand;
      int operand_column = column + static_cast<int>(rest.size());
      if (match.has_operand) {
        operand = rest.substr(match.operand_begin, match.operand_end - match.operand_begin);
        operand_column = column + static_cast<int>(match.operand_begin);
        if (operand.empty()) {
          error(li, operand_column, 1,
                fmt::format("{} needs an address in place of x", match.order->notation));
          return;
        }
      }
      order_statement(li, match.order, nullptr, column, static_cast<int>(rest.size()), operand, operand_column,
                      std::move(found), true);
      return;
    }
    if (w > 0 && (whole_word || !identifier_char(rest[w])) && (w == rest.size() || blank(rest[w])))
      error(li, column, static_cast<int>(w), fmt::format("unknown order '{}'", word));
    else
      error(li, column, static_cast<int>(rest.size()),
            fmt::format("cannot read '{}' as an order (expected a mnemonic such as LOAD, von Neumann's notation such "
                        "as S(x)->Ac+, a macro or a directive)",
                        rest));
  }

  // `.pair ORDER [| ORDER]`: two orders as one data word: it starts a word
  // and its labels name the word, with no half (a template a program copies
  // into its code). Each half is read as an order line is; a missing right
  // half is the pad order.
  void order_pair(int li, std::string_view code, int column, std::string_view args, int args_column, int include_depth,
                  int expansion_depth) {
    const size_t bar = args.find('|');
    const std::string_view halves[2] = {args.substr(0, bar), bar == std::string_view::npos ? std::string_view() : args.substr(bar + 1)};
    const size_t offsets[2] = {static_cast<size_t>(args_column), static_cast<size_t>(args_column) + bar + 1};
    if (halves[0].find_first_not_of(" \t") == std::string_view::npos) {
      error(li, column, 5, ".pair needs an order (.pair LOAD x | ADD y)");
      return;
    }
    if (bar != std::string_view::npos && halves[1].find('|') != std::string_view::npos) {
      error(li, args_column + static_cast<int>(bar + 1 + halves[1].find('|')), 1, ".pair takes two orders, separated by one |");
      return;
    }
    for (int h = 0; h < 2; ++h) {
      // The half alone at its own columns, so messages point into the line.
      std::string text(code.size(), ' ');
      if (halves[h].find_first_not_of(" \t") == std::string_view::npos) text = "LSH 0";  // the pad
      else text.replace(offsets[h], halves[h].size(), halves[h]);
      const std::size_t before = program_.statements.size();
      statement(li, text, include_depth, expansion_depth);
      const std::size_t added = program_.statements.size() - before;
      if (added == 0) return;  // reported
      if (added != 1 || program_.statements.back().kind != Statement::Kind::Order || !program_.statements.back().labels.empty()) {
        error(li, static_cast<int>(offsets[h]), static_cast<int>(halves[h].size()),
              ".pair takes orders (a mnemonic, von Neumann's or Stallings' notation), not labels, directives or macros");
        return;
      }
      program_.statements.back().pair_word = h == 0;
    }
  }

  void order_statement(int li, const OrderInfo* order, const HalfPair* pair, int column, int width,
                       std::string_view operand, int operand_column, std::vector<LabelDef> found,
                       bool by_notation = false, bool half_named = false) {
    Statement s;
    s.kind = Statement::Kind::Order;
    s.half_named = half_named;
    s.line = li;
    s.order = order;
    s.pair = pair;
    s.head_column = column;
    s.head_width = width;
    const std::vector<Token> tokens = lex(operand, operand_column);
    size_t pos = 0;
    // Name the order as it was written: by mnemonic, or by its notation.
    const std::string_view name = !order ? pair->name : by_notation ? order->notation : order->mnemonic;
    const Operand kind = order ? order->operand : Operand::JumpTarget;
    if (tokens[0].kind != Tok::End) {
      if (kind == Operand::None)
        throw SyntaxError{tokens[0].column, tokens[0].width, fmt::format("{} takes no address", name)};
      Argument a;
      ExpressionParser parser(tokens, pos);
      a.expr = parser.operand();
      a.column = a.expr->column;
      a.width = a.expr->width;
      if (tokens[pos].kind != Tok::End)
        throw SyntaxError{tokens[pos].column, tokens[pos].width,
                          fmt::format("unexpected {} after the address", show(tokens[pos]))};
      s.args.push_back(std::move(a));
    } else if (kind != Operand::None && kind != Operand::Count) {
      throw SyntaxError{tokens[0].column, 1,
                        fmt::format("{} needs {}", name,
                                    kind == Operand::Character ? "a printer character, such as 'A' or 11"
                                                               : "an address")};
    }
    place_statement(li, std::move(s), std::move(found));
  }

  void place_statement(int li, Statement&& s, std::vector<LabelDef> found) {
    s.labels = std::move(found);
    const int index = add_statement(std::move(s));
    for (const LabelDef& l : program_.statements[static_cast<size_t>(index)].labels)
      define(li, l.name, l.column, l.width, SymbolInfo::Kind::Label, index);
  }

  // Directive arguments: comma-separated expressions or decimal literals.
  void directive(int li, Statement::Kind kind, int column, int width, std::string_view args, int args_column,
                 std::vector<LabelDef> found) {
    Statement s;
    s.kind = kind;
    s.line = li;
    s.head_column = column;
    s.head_width = width;
    const std::vector<Token> tokens = lex(args, args_column);
    size_t pos = 0;
    const std::string name = program_.lines[static_cast<size_t>(li)].text.substr(static_cast<size_t>(column),
                                                                                       static_cast<size_t>(width));
    auto expect_end = [&] {
      if (tokens[pos].kind != Tok::End)
        throw SyntaxError{tokens[pos].column, tokens[pos].width,
                          fmt::format("unexpected {} after the arguments of {}", show(tokens[pos]), name)};
    };
    auto expression = [&](bool with_half) {
      Argument a;
      ExpressionParser parser(tokens, pos);
      if (tokens[pos].kind == Tok::End)
        throw SyntaxError{tokens[pos].column, 1, fmt::format("{} needs a value", name)};
      a.expr = with_half ? parser.operand() : parser.expression();
      a.column = a.expr->column;
      a.width = a.expr->width;
      s.args.push_back(std::move(a));
    };
    auto decimal = [&] {
      Argument a;
      const Token first = tokens[pos];
      a.column = first.column;
      if (first.kind == Tok::Minus || first.kind == Tok::Plus) {
        a.negative = first.kind == Tok::Minus;
        ++pos;
      }
      const Token& t = tokens[pos];
      if (t.kind != Tok::Decimal && t.kind != Tok::Integer)
        throw SyntaxError{t.column, t.width, fmt::format("expected a decimal number such as -0.375, found {}", show(t))};
      a.decimal = std::string(t.text);
      a.width = t.column + t.width - a.column;
      ++pos;
      s.args.push_back(std::move(a));
    };
    auto list = [&](auto item) {
      item();
      while (tokens[pos].kind == Tok::Comma) {
        ++pos;
        item();
      }
      expect_end();
    };
    switch (kind) {
      case Statement::Kind::Word:
      case Statement::Kind::Addr: list([&] { expression(false); }); break;
      case Statement::Kind::Frac: list(decimal); break;
      case Statement::Kind::Scaled:
        decimal();
        if (tokens[pos].kind != Tok::Comma)
          throw SyntaxError{tokens[pos].column, tokens[pos].width,
                            fmt::format("expected ',' and a scale exponent (.scaled 3.25, 4 is 3.25 * 2^-4), found {}",
                                        show(tokens[pos]))};
        ++pos;
        expression(false);
        expect_end();
        break;
      case Statement::Kind::Reserve:
      case Statement::Kind::Org:
      case Statement::Kind::Drum:
        expression(false);
        expect_end();
        break;
      case Statement::Kind::Start:
        expression(true);
        expect_end();
        break;
      case Statement::Kind::Left:
      case Statement::Kind::Tape:
      case Statement::Kind::Memory: expect_end(); break;
      case Statement::Kind::Printout: {
        // The declaration is checked here, where its column is known; the image keeps it.
        const Token& t = tokens[pos];
        if (t.kind != Tok::String)
          throw SyntaxError{t.column, t.width,
                            fmt::format("expected a declaration in quotes (.printout \"cycle E E1:18 E2:18\"), found {}", show(t))};
        ++pos;
        expect_end();
        try {
          (void)read_printout_shape(std::string(t.text));
        } catch (const PrintoutSyntaxError& e) {
          throw SyntaxError{t.column + 1 + e.column, 1, fmt::format("{} (expected {})", e.what, e.expected)};
        }
        s.printout = std::string(t.text);
        add_statement(std::move(s));
        return;
      }
      case Statement::Kind::Equ: {
        const Token& n = tokens[pos];
        if (n.kind != Tok::Identifier)
          throw SyntaxError{n.column, n.width, fmt::format("expected a name after .equ, found {}", show(n))};
        ++pos;
        if (tokens[pos].kind != Tok::Comma)
          throw SyntaxError{tokens[pos].column, tokens[pos].width,
                            fmt::format("expected ',' after the name (.equ NAME, VALUE), found {}", show(tokens[pos]))};
        ++pos;
        expression(true);
        expect_end();
        s.equ_name = std::string(n.text);
        if (s.equ_name[0] == '@' && line(li).expansion < 0)
          throw SyntaxError{n.column, n.width, fmt::format("local name {} outside a macro", n.text)};
        const int index = add_statement(std::move(s));
        define(li, std::string(n.text), n.column, n.width, SymbolInfo::Kind::Equ, index);
        return;
      }
      default: break;
    }
    place_statement(li, std::move(s), std::move(found));
  }

  void include(int li, int column, std::string_view args, int args_column, int depth, int expansion_depth) {
    const std::vector<Token> tokens = lex(args, args_column);
    if (tokens[0].kind != Tok::String)
      throw SyntaxError{tokens[0].column, tokens[0].width,
                        fmt::format("expected a file name in quotes after .include, found {}", show(tokens[0]))};
    if (tokens[1].kind != Tok::End)
      throw SyntaxError{tokens[1].column, tokens[1].width, fmt::format("unexpected {} after the file name", show(tokens[1]))};
    const Token& file = tokens[0];
    if (file.text.empty()) throw SyntaxError{file.column, file.width, "empty file name after .include"};
    const SourceFile& from = program_.files[static_cast<size_t>(line(li).origin.file)];
    std::filesystem::path path(std::string(file.text));
    if (path.is_relative()) path = std::filesystem::path(from.name).parent_path() / path;
    const std::string name = path.lexically_normal().string();
    if (std::find(stack_.begin(), stack_.end(), name) != stack_.end()) {
      std::string chain;
      for (auto it = std::find(stack_.begin(), stack_.end(), name); it != stack_.end(); ++it) chain += *it + " -> ";
      error(li, file.column, file.width, fmt::format("include loop: {}{}", chain, name));
      return;
    }
    if (depth + 1 >= kMaxIncludeDepth) {
      error(li, column, 8, fmt::format("includes nested too deeply (expected at most {} levels)", kMaxIncludeDepth));
      return;
    }
    std::string contents, why;
    if (!files_(name, contents, why)) {
      error(li, file.column, file.width, fmt::format("cannot open include file '{}': {}", name, why));
      return;
    }
    (void)expansion_depth;
    const int index = static_cast<int>(program_.files.size());
    program_.files.push_back({name, split_lines(contents)});
    stack_.push_back(name);
    read_file(index, depth + 1);
    stack_.pop_back();
    if (defining_) {
      // A macro must end in the file it began in.
      finish();
    }
  }

  void begin_macro(int li, int column, std::string_view args, int args_column) {
    if (line(li).expansion >= 0) {
      error(li, column, 6, "macro definition inside a macro expansion");
      return;
    }
    const std::vector<Token> tokens = lex(args, args_column);
    size_t pos = 0;
    if (tokens[pos].kind != Tok::Identifier || tokens[pos].text[0] == '@')
      throw SyntaxError{tokens[pos].column, tokens[pos].width,
                        fmt::format("expected a macro name after .macro, found {}", show(tokens[pos]))};
    const Token& name = tokens[pos++];
    const std::string n(name.text);
    if (find_mnemonic(n) || find_half_pair(n))
      throw SyntaxError{name.column, name.width, fmt::format("macro name '{}' is an order's mnemonic", n)};
    if (const auto old = macros_.find(n); old != macros_.end())
      throw SyntaxError{name.column, name.width,
                        fmt::format("macro {} is already defined (at {})", n, where(old->second.line, 0))};
    Macro m;
    m.name = n;
    m.line = li;
    if (tokens[pos].kind == Tok::Comma) ++pos;  // .macro NAME, a, b is accepted too
    while (tokens[pos].kind != Tok::End) {
      const Token& p = tokens[pos];
      if (p.kind != Tok::Identifier || p.text[0] == '@')
        throw SyntaxError{p.column, p.width, fmt::format("expected a parameter name, found {}", show(p))};
      if (std::find(m.parameters.begin(), m.parameters.end(), p.text) != m.parameters.end())
        throw SyntaxError{p.column, p.width, fmt::format("parameter '{}' is named twice", p.text)};
      m.parameters.emplace_back(p.text);
      ++pos;
      if (tokens[pos].kind == Tok::Comma) {
        ++pos;
        if (tokens[pos].kind == Tok::End)
          throw SyntaxError{tokens[pos].column, 1, "expected a parameter name after ','"};
      } else if (tokens[pos].kind != Tok::End) {
        throw SyntaxError{tokens[pos].column, tokens[pos].width,
                          fmt::format("expected ',' between parameters, found {}", show(tokens[pos]))};
      }
    }
    macro_ = std::move(m);
    defining_ = true;
  }

  struct MacroArgument {
    std::string text;
    int column;
  };

  void expand(int li, const Macro& m, int column, int width, std::string_view args, int args_column,
              int include_depth, int expansion_depth) {
    if (expansion_depth >= kMaxExpansionDepth) {
      error(li, column, width,
            fmt::format("macro expansion nested too deeply (expected at most {} levels; does {} call itself?)",
                        kMaxExpansionDepth, m.name));
      return;
    }
    // Split at commas outside parentheses and quotes.
    std::vector<MacroArgument> values;
    {
      size_t i = 0;
      while (i < args.size() && blank(args[i])) ++i;
      if (i < args.size()) {
        size_t start = i;
        int depth = 0;
        auto push = [&](size_t end) {
          size_t a = start, b = end;
          while (a < b && blank(args[a])) ++a;
          while (b > a && blank(args[b - 1])) --b;
          if (a == b)
            throw SyntaxError{args_column + static_cast<int>(std::min(a, args.size() - 1)), 1,
                              fmt::format("empty argument to macro {}", m.name)};
          values.push_back({std::string(args.substr(a, b - a)), args_column + static_cast<int>(a)});
        };
        for (; i < args.size(); ++i) {
          const char c = args[i];
          if (const size_t n = char_literal_length(args, i); n > 0) {
            i += n - 1;
          } else if (c == '"') {
            const size_t close = args.find('"', i + 1);
            i = close == std::string_view::npos ? args.size() - 1 : close;
          } else if (c == '(') {
            ++depth;
          } else if (c == ')') {
            --depth;
          } else if (c == ',' && depth <= 0) {
            push(i);
            start = i + 1;
          }
        }
        push(args.size());
      }
    }
    if (values.size() != m.parameters.size())
      throw SyntaxError{column, width,
                        fmt::format("macro {} takes {} argument{}, given {}", m.name, m.parameters.size(),
                                    m.parameters.size() == 1 ? "" : "s", values.size())};
    const int id = static_cast<int>(program_.expansions.size());
    const LogicalLine& call = line(li);
    program_.expansions.push_back({m.name, call.origin, call.origin_column(column), call.expansion});
    for (const Macro::BodyLine& body : m.body) {
      LogicalLine out;
      out.origin = body.origin;
      out.expansion = id;
      substitute(body.text, m, values, id, out);
      process(std::move(out), include_depth, expansion_depth + 1);
    }
  }

  // Replaces parameter names by the call's arguments and gives local labels
  // (@name) this expansion's number, outside comments and quotes.
  static void substitute(const std::string& text, const Macro& m, const std::vector<MacroArgument>& values, int id,
                         LogicalLine& out) {
    const size_t code_end = code_part(text).size();
    auto emit = [&](std::string_view s, int from) {
      out.text += s;
      for (size_t k = 0; k < s.size(); ++k) out.columns.push_back(from);
    };
    size_t i = 0;
    auto copy = [&](size_t n) {
      for (size_t k = 0; k < n && i < text.size(); ++k, ++i) {
        out.text += text[i];
        out.columns.push_back(static_cast<int>(i));
      }
    };
    while (i < text.size()) {
      const char c = text[i];
      if (i >= code_end) {
        copy(text.size() - i);
        break;
      }
      if (const size_t n = char_literal_length(text, i); n > 0) {
        copy(n);
        continue;
      }
      if (c == '"') {
        const size_t close = text.find('"', i + 1);
        copy(close == std::string::npos ? text.size() - i : close - i + 1);
        continue;
      }
      const bool local = c == '@' && i + 1 < text.size() && identifier_start(text[i + 1]);
      if (local || (identifier_start(c) && (i == 0 || !identifier_char(text[i - 1])))) {
        size_t j = i + 1;
        while (j < text.size() && identifier_char(text[j])) ++j;
        const std::string_view name = std::string_view(text).substr(i, j - i);
        const int from = static_cast<int>(i);
        if (local) {
          for (size_t k = i; k < j; ++k) {
            out.text += text[k];
            out.columns.push_back(static_cast<int>(k));
          }
          emit(fmt::format("_{}", id), from);
        } else if (const auto p = std::find(m.parameters.begin(), m.parameters.end(), name); p != m.parameters.end()) {
          emit(values[static_cast<size_t>(p - m.parameters.begin())].text, from);
        } else {
          for (size_t k = i; k < j; ++k) {
            out.text += text[k];
            out.columns.push_back(static_cast<int>(k));
          }
        }
        i = j;
        continue;
      }
      out.text += c;
      out.columns.push_back(static_cast<int>(i));
      ++i;
    }
  }

  const FileReader& files_;
  Program& program_;
  Reporter& report_;
  std::map<std::string, Macro> macros_;
  bool defining_ = false;
  bool too_long_ = false;
  Macro macro_;

 public:
  std::vector<std::string> stack_;
};

}  // namespace

void read_program(const std::string& name, const std::string& contents, const FileReader& files, Program& program,
                  Reporter& report) {
  program.files.push_back({name, split_lines(contents)});
  Reader reader(files, program, report);
  reader.stack_.push_back(std::filesystem::path(name).lexically_normal().string());
  reader.read_file(0, 0);
  reader.finish();
}

}  // namespace maniac::assembly
