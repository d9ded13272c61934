#include "asm/notation.hpp"

#include <cctype>
#include <string>
#include <vector>

#include "asm/source.hpp"

namespace maniac::assembly {

namespace {
bool blank(char c) { return c == ' ' || c == '\t'; }

std::string without_spaces(std::string_view s) {
  std::string out;
  for (char c : s)
    if (!blank(c)) out += c;
  return out;
}
}  // namespace

NotationMatch match_notation(std::string_view text) {
  // The text without blanks, remembering where each kept character was.
  std::string compact;
  std::vector<size_t> where;
  for (size_t i = 0; i < text.size(); ++i) {
    if (const size_t n = char_literal_length(text, i); n > 0) {
      for (size_t k = 0; k < n; ++k) {
        compact += text[i + k];
        where.push_back(i + k);
      }
      i += n - 1;
      continue;
    }
    if (blank(text[i])) continue;
    compact += text[i];
    where.push_back(i);
  }
  NotationMatch best;
  size_t best_score = 0;
  for (const OrderInfo& o : kOrders) {
    const std::string form = without_spaces(o.notation);
    const size_t x = form.find('x');
    if (x != std::string::npos) {
      const std::string_view prefix = std::string_view(form).substr(0, x);
      const std::string_view suffix = std::string_view(form).substr(x + 1);
      if (compact.size() < prefix.size() + suffix.size()) continue;
      if (compact.compare(0, prefix.size(), prefix) != 0) continue;
      if (compact.compare(compact.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      const size_t score = prefix.size() + suffix.size();
      if (score < best_score || (best.order != nullptr && score == best_score)) continue;
      best = {&o, true, 0, 0};
      best_score = score;
      const size_t middle = compact.size() - score;
      if (middle == 0) {
        best.operand_begin = best.operand_end = prefix.empty() ? 0 : where[prefix.size() - 1] + 1;
      } else {
        best.operand_begin = where[prefix.size()];
        best.operand_end = where[prefix.size() + middle - 1] + 1;
      }
      continue;
    }
    // No x in the form: the whole statement is the form, or the form, a
    // blank, and an address (a count for the shifts; for the others, an error
    // the reader reports as such).
    if (compact == form && form.size() > best_score) {
      best = {&o, false, 0, 0};
      best_score = form.size();
      continue;
    }
    if (text.size() > o.notation.size() &&
        text.substr(0, o.notation.size()) == o.notation && blank(text[o.notation.size()]) &&
        o.notation.size() > best_score) {
      best = {&o, true, o.notation.size(), text.size()};
      best_score = o.notation.size();
    }
  }
  return best;
}

NotationMatch match_stallings(std::string_view text) {
  auto upper = [](char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); };
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::string compact;  // upper case, no blanks
  std::vector<size_t> where;
  for (size_t i = 0; i < text.size(); ++i) {
    if (blank(text[i])) continue;
    compact += upper(text[i]);
    where.push_back(i);
  }
  NotationMatch best;
  size_t best_score = 0;
  for (const OrderInfo& o : kOrders) {
    const std::string_view form = o.stallings;
    const size_t space = form.find(' ');
    if (space == std::string_view::npos) continue;  // LSH, RSH: the mnemonics themselves
    const std::string_view op = form.substr(0, space);
    const std::string_view word = op.substr(0, op.find('+'));
    // The operation word as a word: what follows it is not part of a longer name.
    if (text.size() <= word.size() || word_char(text[word.size()])) continue;
    bool same = true;
    for (size_t i = 0; i < word.size() && same; ++i) same = upper(text[i]) == word[i];
    if (!same) continue;
    std::string pattern;
    for (char c : form)
      if (!blank(c)) pattern += c == 'x' ? 'x' : upper(c);
    const size_t x = pattern.find('x');
    const std::string_view prefix = std::string_view(pattern).substr(0, x == std::string::npos ? pattern.size() : x);
    const std::string_view suffix = x == std::string::npos ? std::string_view() : std::string_view(pattern).substr(x + 1);
    if (x == std::string::npos ? compact != prefix : compact.size() <= prefix.size() + suffix.size()) continue;
    if (compact.compare(0, prefix.size(), prefix) != 0) continue;
    if (compact.compare(compact.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const size_t score = prefix.size() + suffix.size();
    if (score <= best_score) continue;
    best_score = score;
    best = {&o, x != std::string::npos, 0, 0};
    if (best.has_operand) {
      best.operand_begin = where[prefix.size()];
      best.operand_end = where[compact.size() - suffix.size() - 1] + 1;
    }
  }
  return best;
}

}  // namespace maniac::assembly
