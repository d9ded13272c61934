// The order code: one table, read by the decoder, the timing, the assembler
// and the disassembler, so none of them can drift from the others.
//
// An order is 20 bits: an 8-bit operation code and a 12-bit address. A word
// holds two, the left order in its high 20 bits (machine bits 0-19) and the
// right order in its low 20 bits (bits 20-39). Codes 0-21 are the IAS order
// code as numbered by IASSim; 22-26 are this project's input/output and drum
// orders (see docs/machine.md for why each one exists and what it is modelled on).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "emulator/word.hpp"

namespace maniac {

enum class Op : std::uint8_t {
  Halt = 0,
  Load = 1,        // S(x)->Ac+
  LoadNeg = 2,     // S(x)->Ac-
  LoadAbs = 3,     // S(x)->AcM
  LoadNegAbs = 4,  // S(x)->Ac-M
  Add = 5,         // S(x)->Ah+
  Sub = 6,         // S(x)->Ah-
  AddAbs = 7,      // S(x)->AhM
  SubAbs = 8,      // S(x)->Ah-M
  LoadR = 9,       // S(x)->R
  RToA = 10,       // R->A
  Mul = 11,        // S(x)*R->A
  Div = 12,        // A/S(x)->R
  JumpLeft = 13,   // Cu->S(x)
  JumpRight = 14,  // Cu'->S(x)
  JumpPlusLeft = 15,   // Cc->S(x)
  JumpPlusRight = 16,  // Cc'->S(x)
  Store = 17,          // At->S(x)
  StoreAddrLeft = 18,  // Ap->S(x)
  StoreAddrRight = 19, // Ap'->S(x)
  ShiftLeft = 20,      // L
  ShiftRight = 21,     // R
  DrumRead = 22,       // drum block -> S(x)...
  DrumWrite = 23,      // S(x)... -> drum block
  TapeRead = 24,       // next tape word -> S(x)
  PrintWord = 25,      // S(x) -> printer, as octal digits
  PrintChar = 26,      // character x -> printer
};

inline constexpr int kOpCount = 27;

// What the 12-bit address field means for an order.
enum class Operand : std::uint8_t {
  None,        // ignored (written as 0)
  Memory,      // a word of Williams memory: must be < 1024 when executed
  JumpTarget,  // a word of Williams memory, entered at the order's half
  Count,       // a shift count, 0-4095 (0 shifts nothing)
  Character,   // a printer character code (see printer.hpp)
};

// Time classes: a profile gives each one its time; the breakdown reports them.
enum class TimeClass : std::uint8_t {
  AddType,    // loads, adds, subtracts, R->A
  Multiply,
  Divide,
  Transfer,   // jumps
  Store,      // At->S(x)
  AddressStore,  // Ap->S(x), Ap'->S(x)
  Shift,
  Drum,
  Tape,
  Printer,
  Halt,
};
inline constexpr int kTimeClassCount = 11;

struct OrderInfo {
  Op op;
  std::string_view mnemonic;  // modern mnemonic, as the assembler reads it
  std::string_view notation;  // von Neumann's notation (x stands for the address)
  std::string_view stallings; // Stallings' (and IASSim's) notation, LOAD M(x); empty: none
  Operand operand;
  TimeClass time_class;
  bool writes_memory;         // stores and input: the decoder must re-read code
  std::string_view summary;   // one line, for --help and the disassembler's comments
};

inline constexpr std::array<OrderInfo, kOpCount> kOrders{{
    {Op::Halt, "HALT", "Halt", "", Operand::None, TimeClass::Halt, false, "stop the machine"},
    {Op::Load, "LOAD", "S(x)->Ac+", "LOAD M(x)", Operand::Memory, TimeClass::AddType, false, "A <- M(x)"},
    {Op::LoadNeg, "LOADN", "S(x)->Ac-", "LOAD -M(x)", Operand::Memory, TimeClass::AddType, false, "A <- -M(x)"},
    {Op::LoadAbs, "LOADM", "S(x)->AcM", "LOAD |M(x)|", Operand::Memory, TimeClass::AddType, false, "A <- |M(x)|"},
    {Op::LoadNegAbs, "LOADNM", "S(x)->Ac-M", "LOAD -|M(x)|", Operand::Memory, TimeClass::AddType, false, "A <- -|M(x)|"},
    {Op::Add, "ADD", "S(x)->Ah+", "ADD M(x)", Operand::Memory, TimeClass::AddType, false, "A <- A + M(x)"},
    {Op::Sub, "SUB", "S(x)->Ah-", "SUB M(x)", Operand::Memory, TimeClass::AddType, false, "A <- A - M(x)"},
    {Op::AddAbs, "ADDM", "S(x)->AhM", "ADD |M(x)|", Operand::Memory, TimeClass::AddType, false, "A <- A + |M(x)|"},
    {Op::SubAbs, "SUBM", "S(x)->Ah-M", "SUB |M(x)|", Operand::Memory, TimeClass::AddType, false, "A <- A - |M(x)|"},
    {Op::LoadR, "LOADR", "S(x)->R", "LOAD MQ,M(x)", Operand::Memory, TimeClass::AddType, false, "R <- M(x)"},
    {Op::RToA, "RTOA", "R->A", "LOAD MQ", Operand::None, TimeClass::AddType, false, "A <- R"},
    {Op::Mul, "MUL", "S(x)*R->A", "MUL M(x)", Operand::Memory, TimeClass::Multiply, false, "A:R <- M(x) * R"},
    {Op::Div, "DIV", "A/S(x)->R", "DIV M(x)", Operand::Memory, TimeClass::Divide, false, "R <- A / M(x), A <- remainder"},
    {Op::JumpLeft, "JMPL", "Cu->S(x)", "JUMP M(x,0:19)", Operand::JumpTarget, TimeClass::Transfer, false, "go to the left order of x"},
    {Op::JumpRight, "JMPR", "Cu'->S(x)", "JUMP M(x,20:39)", Operand::JumpTarget, TimeClass::Transfer, false, "go to the right order of x"},
    {Op::JumpPlusLeft, "JGEL", "Cc->S(x)", "JUMP+ M(x,0:19)", Operand::JumpTarget, TimeClass::Transfer, false, "if A >= 0 go to the left order of x"},
    {Op::JumpPlusRight, "JGER", "Cc'->S(x)", "JUMP+ M(x,20:39)", Operand::JumpTarget, TimeClass::Transfer, false, "if A >= 0 go to the right order of x"},
    {Op::Store, "STOR", "At->S(x)", "STOR M(x)", Operand::Memory, TimeClass::Store, true, "M(x) <- A"},
    {Op::StoreAddrLeft, "STAL", "Ap->S(x)", "STOR M(x,8:19)", Operand::Memory, TimeClass::AddressStore, true, "left address field of M(x) <- low 12 bits of A (Stallings' reading)"},
    {Op::StoreAddrRight, "STAR", "Ap'->S(x)", "STOR M(x,28:39)", Operand::Memory, TimeClass::AddressStore, true, "right address field of M(x) <- low 12 bits of A (Stallings' reading)"},
    {Op::ShiftLeft, "LSH", "L", "LSH", Operand::Count, TimeClass::Shift, false, "A <- A * 2^x"},
    {Op::ShiftRight, "RSH", "R", "RSH", Operand::Count, TimeClass::Shift, false, "A <- A / 2^x (toward minus infinity)"},
    {Op::DrumRead, "DRD", "Dr->S(x)", "", Operand::Memory, TimeClass::Drum, true, "drum block named by A -> M(x)..."},
    {Op::DrumWrite, "DWR", "S(x)->Dr", "", Operand::Memory, TimeClass::Drum, false, "M(x)... -> drum block named by A"},
    {Op::TapeRead, "INP", "T->S(x)", "", Operand::Memory, TimeClass::Tape, true, "M(x) <- next word of the input tape"},
    {Op::PrintWord, "PRW", "S(x)->P", "", Operand::Memory, TimeClass::Printer, false, "print M(x) as 14 octal digits"},
    {Op::PrintChar, "PRC", "x->P", "", Operand::Character, TimeClass::Printer, false, "print character x"},
}};

constexpr const OrderInfo* order_info(unsigned code) {
  return code < kOrders.size() ? &kOrders[code] : nullptr;
}
const OrderInfo* find_mnemonic(std::string_view mnemonic);  // case-insensitive
const OrderInfo* find_notation(std::string_view notation);  // exact, spaces ignored
std::string_view time_class_name(TimeClass c);

// Order fields within a word.
inline constexpr unsigned kAddressBits = 12;
inline constexpr unsigned kOpBits = 8;
inline constexpr unsigned kOrderBits = 20;
inline constexpr std::uint32_t kAddressMask = (1u << kAddressBits) - 1;
inline constexpr std::uint32_t kOrderMask = (1u << kOrderBits) - 1;
inline constexpr unsigned kMemoryWords = 1024;  // MANIAC I's Williams memory

struct Order {
  std::uint8_t code;
  std::uint16_t address;
};
constexpr std::uint32_t order_bits(Word w, bool right) {
  return static_cast<std::uint32_t>(bits(w) >> (right ? 0 : kOrderBits)) & kOrderMask;
}
constexpr Order split_order(std::uint32_t order20) {
  return {static_cast<std::uint8_t>(order20 >> kAddressBits),
          static_cast<std::uint16_t>(order20 & kAddressMask)};
}
constexpr Order order_at(Word w, bool right) { return split_order(order_bits(w, right)); }
constexpr std::uint32_t join_order(Order o) {
  return (std::uint32_t{o.code} << kAddressBits) | (o.address & kAddressMask);
}
constexpr Word make_word(Order left, Order right) {
  return from_bits((std::uint64_t{join_order(left)} << kOrderBits) | join_order(right));
}
// The address-modify orders: put the low 12 bits of A into one address field of w.
constexpr Word with_address(Word w, bool right, std::uint32_t address) {
  const unsigned shift = right ? 0 : kOrderBits;
  const std::uint64_t field = std::uint64_t{kAddressMask} << shift;
  return from_bits((bits(w) & ~field) | (std::uint64_t{address & kAddressMask} << shift));
}

}  // namespace maniac
