// Von Neumann's notation for orders, as the order table spells it: S(x)->Ac+
// with an address expression written in place of x. Matching ignores spaces
// (outside quotes) and prefers the longest fitting form, so S(a)->P is the
// word printer order, not the character order x->P with x = "S(a)".
#pragma once

#include <string_view>

#include "emulator/orders.hpp"

namespace maniac::assembly {

struct NotationMatch {
  const OrderInfo* order = nullptr;
  bool has_operand = false;
  size_t operand_begin = 0;  // within the matched text
  size_t operand_end = 0;
};

// `text` is the statement with labels and comment removed.
NotationMatch match_notation(std::string_view text);

// Stallings' notation (IASSim's), the order table's third form: the operation
// word (LOAD, ADD, SUB, MUL, DIV, JUMP, JUMP+, STOR) and the operand's form
// (M(x), -M(x), |M(x)|, -|M(x)|, MQ,M(x), MQ, M(x,0:19), M(x,20:39), M(x,8:19),
// M(x,28:39)), case and blanks ignored but for a word break after the
// operation word (LOADM (x) is the mnemonic LOADM), x an address expression.
NotationMatch match_stallings(std::string_view text);

}  // namespace maniac::assembly
