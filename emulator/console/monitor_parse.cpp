#include "emulator/console/monitor_parse.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

#include "emulator/orders.hpp"

namespace maniac::monitor {

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size() || line[i] == '#') break;
    Token t;
    t.begin = i;
    if (line[i] == '"') {
      t.quoted = true;
      ++i;
      for (;;) {
        if (i >= line.size()) throw CommandError("unterminated string (expected a closing \")");
        const char c = line[i++];
        if (c == '"') break;
        if (c == '\\' && i < line.size()) {
          const char e = line[i++];
          t.text += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        } else {
          t.text += c;
        }
      }
    } else {
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) t.text += line[i++];
    }
    t.end = i;
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<std::string> split_actions(std::string_view text) {
  std::vector<std::string> out;
  std::string current;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') quoted = !quoted;
    if (c == '\\' && quoted && i + 1 < text.size()) {
      current += c;
      current += text[++i];
      continue;
    }
    if (c == ';' && !quoted) {
      out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(current);
  std::vector<std::string> kept;
  for (auto& a : out) {
    const auto first = a.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    kept.push_back(a.substr(first, a.find_last_not_of(" \t") - first + 1));
  }
  return kept;
}

bool same_word(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::optional<std::uint64_t> parse_number(std::string_view text, unsigned radix) {
  if (text.size() > 2 && text[0] == '0' && std::isalpha(static_cast<unsigned char>(text[1]))) {
    switch (std::tolower(static_cast<unsigned char>(text[1]))) {
      case 'o': radix = 8; break;
      case 'd': radix = 10; break;
      case 'x': radix = 16; break;
      case 'b': radix = 2; break;
      default: return std::nullopt;
    }
    text.remove_prefix(2);
  }
  if (text.empty()) return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, static_cast<int>(radix));
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_fraction(std::string_view text) {
  if (text.find('.') == std::string_view::npos) return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  if (s.find_first_of("0123456789") == std::string::npos) return std::nullopt;
  return v;
}

std::optional<Nanoseconds> parse_time(std::string_view text, bool bare_is_ns) {
  std::size_t used = 0;
  while (used < text.size() && (std::isdigit(static_cast<unsigned char>(text[used])) || text[used] == '.')) ++used;
  if (used == 0) return std::nullopt;
  const std::string number(text.substr(0, used));
  const std::string_view unit = text.substr(used);
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (end != number.c_str() + number.size()) return std::nullopt;
  double scale;
  if (unit.empty()) {
    if (!bare_is_ns) return std::nullopt;
    scale = 1;
  } else if (unit == "ns") scale = 1;
  else if (unit == "us") scale = 1e3;
  else if (unit == "ms") scale = 1e6;
  else if (unit == "s") scale = 1e9;
  else if (unit == "min") scale = 60e9;
  else if (unit == "h") scale = 3600e9;
  else return std::nullopt;
  const double ns = v * scale;
  if (!(ns >= 0) || ns > 9e18) return std::nullopt;
  return static_cast<Nanoseconds>(std::llround(ns));
}

std::optional<std::uint32_t> Symbols::find(std::string_view name) const {
  const Symbol* s = symbol(name);
  return s ? std::optional<std::uint32_t>(s->value) : std::nullopt;
}

const Symbol* Symbols::symbol(std::string_view name) const {
  for (const auto& s : symbols_)
    if (s.name == name) return &s;
  return nullptr;
}

std::string Symbols::name_of(std::uint32_t address) const {
  const Symbol* best = nullptr;
  for (const auto& s : symbols_) {
    if (s.value > address || address - s.value > 077) continue;
    auto section = [](const Symbol& t) { return t.name.starts_with("sec_"); };
    if (best == nullptr || s.value > best->value || (s.value == best->value && !section(s) && section(*best)))
      best = &s;
  }
  if (best == nullptr) return {};
  if (best->value == address) return best->name;
  return fmt::format("{}+{:o}", best->name, address - best->value);
}

namespace {
bool symbol_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }
}  // namespace

std::optional<std::int64_t> evaluate(std::string_view text, const Symbols& symbols, std::string& why) {
  std::int64_t total = 0;
  std::size_t i = 0;
  bool first = true;
  if (text.empty()) {
    why = "an empty expression";
    return std::nullopt;
  }
  while (i < text.size()) {
    int sign = 1;
    if (text[i] == '+' || text[i] == '-') {
      sign = text[i] == '-' ? -1 : 1;
      ++i;
    } else if (!first) {
      why = fmt::format("\"{}\" where + or - was expected", text.substr(i));
      return std::nullopt;
    }
    std::size_t j = i;
    while (j < text.size() && symbol_char(text[j])) ++j;
    const std::string_view term = text.substr(i, j - i);
    if (term.empty()) {
      why = fmt::format("a missing term in \"{}\"", text);
      return std::nullopt;
    }
    std::int64_t value;
    if (std::isdigit(static_cast<unsigned char>(term[0]))) {
      const auto n = parse_number(term, 8);
      if (!n || *n > (std::uint64_t{1} << 40)) {
        why = fmt::format("\"{}\" is not an octal number", term);
        return std::nullopt;
      }
      value = static_cast<std::int64_t>(*n);
    } else if (const auto s = symbols.find(term)) {
      value = *s;
    } else {
      why = symbols.empty() ? fmt::format("unknown symbol \"{}\" (no symbols are loaded)", term)
                            : fmt::format("unknown symbol \"{}\"", term);
      return std::nullopt;
    }
    total += sign * value;
    i = j;
    first = false;
  }
  return total;
}

Location parse_location(std::string_view text, const Symbols& symbols, std::string& why) {
  Location loc;
  std::string_view body = text;
  const auto half = [](char c) -> std::optional<bool> {
    if (c == 'L' || c == 'l') return false;
    if (c == 'R' || c == 'r') return true;
    return std::nullopt;
  };
  if (body.size() > 2 && body[body.size() - 2] == ':' && half(body.back())) {
    loc.right = half(body.back());
    body.remove_suffix(2);
  } else if (body.size() > 1 && half(body.back()) && std::isdigit(static_cast<unsigned char>(body[0])) &&
             parse_number(body.substr(0, body.size() - 1), 8)) {
    loc.right = half(body.back());
    body.remove_suffix(1);
  }
  const auto v = evaluate(body, symbols, why);
  if (!v) return loc;
  if (const Symbol* s = symbols.symbol(body); s != nullptr && s->right && !loc.right) {
    loc.right = true;
    loc.half_of_label = true;
  }
  if (*v < 0 || *v >= static_cast<std::int64_t>(kMemoryWords)) {
    why = fmt::format("address {} is outside the memory (0000-1777)", *v < 0 ? fmt::format("-{:o}", -*v) : fmt::format("{:o}", *v));
    return loc;
  }
  loc.word = static_cast<std::uint32_t>(*v);
  why.clear();
  return loc;
}

std::optional<Word> parse_word(std::string_view text, const Symbols& symbols, std::string& why) {
  if (const auto f = parse_fraction(text)) {
    Word w;
    if (!from_fraction(*f, w)) {
      why = fmt::format("fraction {} is outside -1 <= x < 1", text);
      return std::nullopt;
    }
    return w;
  }
  // A bare octal pattern of up to 14 digits is the word's 40 bits as printed.
  if (!text.empty() && std::isdigit(static_cast<unsigned char>(text[0])))
    if (const auto n = parse_number(text, 8)) {
      if (*n > kWordMask) {
        why = fmt::format("{} does not fit in 40 bits", text);
        return std::nullopt;
      }
      return from_bits(*n);
    }
  const auto v = evaluate(text, symbols, why);
  if (!v) return std::nullopt;
  if (*v < -(std::int64_t{1} << 40) || *v > static_cast<std::int64_t>(kWordMask)) {
    why = fmt::format("{} does not fit in 40 bits", text);
    return std::nullopt;
  }
  return wrap(*v);
}

Args::Args(std::string_view line, std::string command, std::string usage)
    : line_(line), command_(std::move(command)), usage_(std::move(usage)) {
  try {
    tokens_ = tokenize(line);
  } catch (const CommandError& e) {
    fail(e.what());
  }
}

void Args::fail(const std::string& what) const {
  throw CommandError(usage_.empty() ? fmt::format("{}: {}", command_, what)
                                    : fmt::format("{}: {}; usage: {}", command_, what, usage_));
}

std::string Args::next(std::string_view what) {
  if (done()) fail(fmt::format("expected {}", what));
  return tokens_[at_++].text;
}

bool Args::accept(std::string_view keyword) {
  if (done() || tokens_[at_].quoted || !same_word(tokens_[at_].text, keyword)) return false;
  ++at_;
  return true;
}

void Args::expect_end() {
  if (!done()) fail(fmt::format("unexpected \"{}\"", tokens_[at_].text));
}

std::string Args::rest() {
  if (done()) return {};
  const std::string out = line_.substr(tokens_[at_].begin);
  at_ = tokens_.size();
  return out;
}

std::uint64_t Args::count(std::string_view what, std::uint64_t min, std::uint64_t max) {
  const std::string t = next(what);
  const auto v = parse_number(t, 10);
  if (!v || *v < min || *v > max) fail(fmt::format("expected {}, got \"{}\"", what, t));
  return *v;
}

Location Args::location(const Symbols& symbols, std::string_view what) {
  const std::string t = next(what);
  std::string why;
  const Location loc = parse_location(t, symbols, why);
  if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
  return loc;
}

namespace {
bool plain_octal(std::string_view t) {
  return !t.empty() && t.find_first_not_of("01234567") == std::string_view::npos;
}
}  // namespace

Range Args::range(const Symbols& symbols, std::string_view what) {
  const std::string t = next(what);
  const auto dots = t.find("..");
  std::string why;
  // SIMH's forms: LO-HI with both ends plain octal numbers (with a symbol,
  // loop-1 is an expression: write loop..loop+7), and LO/N, N words from LO.
  if (const auto dash = t.find('-'); dots == std::string::npos && dash != std::string::npos && dash > 0 &&
                                     plain_octal(std::string_view(t).substr(0, dash)) &&
                                     plain_octal(std::string_view(t).substr(dash + 1))) {
    const Location a = parse_location(std::string_view(t).substr(0, dash), symbols, why);
    if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
    const Location b = parse_location(std::string_view(t).substr(dash + 1), symbols, why);
    if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
    if (b.word < a.word) fail(fmt::format("expected {}, got a range that runs backwards ({:04o}-{:04o})", what, a.word, b.word));
    return {a.word, b.word};
  }
  if (const auto slash = t.find('/'); dots == std::string::npos && slash != std::string::npos && slash > 0) {
    const Location a = parse_location(std::string_view(t).substr(0, slash), symbols, why);
    if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
    const auto n = parse_number(std::string_view(t).substr(slash + 1), 10);
    if (!n || *n == 0 || *n > kMemoryWords - a.word)
      fail(fmt::format("expected {}, got \"{}\" (LO/N: N words from LO, N decimal, at least 1, within the memory)", what, t));
    return {a.word, a.word + static_cast<std::uint32_t>(*n) - 1};
  }
  if (dots == std::string::npos) {
    const Location loc = parse_location(t, symbols, why);
    if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
    return {loc.word, loc.word};
  }
  const Location a = parse_location(std::string_view(t).substr(0, dots), symbols, why);
  if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
  const Location b = parse_location(std::string_view(t).substr(dots + 2), symbols, why);
  if (!why.empty()) fail(fmt::format("expected {}, got {}", what, why));
  if (b.word < a.word) fail(fmt::format("expected {}, got a range that runs backwards ({:04o}..{:04o})", what, a.word, b.word));
  return {a.word, b.word};
}

Word Args::word(const Symbols& symbols, std::string_view what) {
  const std::string t = next(what);
  std::string why;
  const auto w = parse_word(t, symbols, why);
  if (!w) fail(fmt::format("expected {}, got {}", what, why));
  return *w;
}

Nanoseconds Args::time(std::string_view what, bool bare_is_ns) {
  const std::string t = next(what);
  const auto v = parse_time(t, bare_is_ns);
  if (!v) fail(fmt::format("expected {}, got \"{}\"", what, t));
  return *v;
}

}  // namespace maniac::monitor
