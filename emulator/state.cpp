#include "emulator/state.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <limits>
#include <optional>

#include "emulator/files/atomic_file.hpp"
#include "emulator/charset.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/sealed_file.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/slot_decoding.hpp"  // StateCodec decodes every slot of a restored machine

namespace maniac {

namespace {

// Printer text uses a fixed character set without '_', so a space is written
// as '_' and a line of text stays one field.
std::string encode_text(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c == ' ') c = '_';
  return out;
}
std::string decode_text(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c == '_') c = ' ';
  return out;
}

constexpr std::string_view kStateHeader = "maniac-state 3";

std::string slot_text(std::uint32_t slot) { return fmt::format("{} {}", octal(slot / 2, 4), slot % 2 ? 'R' : 'L'); }

}  // namespace

struct StateCodec {
  // What Machine::decode can make of a right order: an order code whose
  // address fits it, an address beyond memory or an illegal order.
  static bool decodable(std::uint8_t op, std::uint16_t address) {
    if (op == Machine::kBadAddress || op == Machine::kIllegal) return true;
    const OrderInfo* info = op < kOpCount ? order_info(op) : nullptr;
    if (info == nullptr) return false;
    if (info->operand == Operand::Memory || info->operand == Operand::JumpTarget) return address < kMemoryWords;
    if (info->operand == Operand::Character) return charset::valid(address);
    return true;
  }

  static std::string format(const Machine& m) {
    std::string out = std::string(kStateHeader) + "\n";
    // A profile from the profile folder is named; any other by its path.
    const bool standard = m.profile_.file.empty() || m.profile_.file == profile_directory() + "/" + m.profile_.name + ".toml";
    out += fmt::format("profile {}\n", standard ? m.profile_.name : m.profile_.file);
    out += fmt::format("registers {} {}\n", octal_word(m.a), octal_word(m.r));
    out += fmt::format("control {}\n", slot_text(m.control));
    out += fmt::format("overflow {} {} {}\n", m.overflow ? 1 : 0, m.overflows, m.stop_on_overflow ? 1 : 0);
    for (std::uint32_t s = 0; s <= kSlots; ++s)
      if (m.overflows_at[s] != 0) out += fmt::format("overflow-at {} {}\n", s, m.overflows_at[s]);
    out += fmt::format("clock {}\norders {}\n", m.clock, m.orders);
    for (std::uint32_t i = 0; i < kMemoryWords; ++i)
      if (m.memory[i] != 0) out += fmt::format("memory {} {}\n", octal(i, 4), octal_word(m.memory[i]));
    for (std::size_t i = 0; i < m.drum.words.size(); ++i)
      if (m.drum.words[i] != 0) out += fmt::format("drum {} {}\n", octal(i, 6), octal_word(m.drum.words[i]));
    for (Word w : m.tape.words) out += fmt::format("tape {}\n", octal_word(w));
    out += fmt::format("tape-position {}\n", m.tape.position);
    std::string_view printed = m.printer.output;
    for (size_t nl; (nl = printed.find('\n')) != std::string_view::npos; printed.remove_prefix(nl + 1))
      out += fmt::format("print {}\n", encode_text(printed.substr(0, nl)));
    if (!printed.empty()) out += fmt::format("print-tail {}\n", encode_text(printed));

    const ReadAround& ra = m.read_around;
    out += fmt::format("read-around {} {} {} {} {} {} {} {}\n", read_around_policy_name(ra.policy_), fmt::format("{:a}", ra.error_rate_),
                       octal(ra.rng_ >> 32, 11), octal(ra.rng_ & 0xffffffffu, 11), ra.until_error(), ra.accesses(), ra.failures_, ra.injected_);
    // The seed a restart begins from again (ReadAround::restarted), apart from
    // the line above so that a state written before it was kept still reads.
    out += fmt::format("read-around-seed {} {}\n", octal(ra.seed_ >> 32, 11), octal(ra.seed_ & 0xffffffffu, 11));
    for (std::uint32_t i = 0; i < kMemoryWords; ++i)
      if (ra.worst(i) != 0 || ra.round(i) != -1)
        out += fmt::format("spot {} {} {} {} {}\n", octal(i, 4), ra.disturbed(i), ra.round(i), ra.worst(i), ra.failed(i) ? 1 : 0);

    for (std::uint32_t s = 0; s <= kSlots; ++s)
      if (m.cells_[s].executions != 0 || m.extra_time_[s] != 0)
        out += fmt::format("ledger {} {} {} {} {}\n", s, m.cells_[s].executions, m.extra_time_[s], m.cells_[s].slot.cost,
                           m.cells_[s].slot.time_class);
    const Breakdown& f = m.folded_;
    for (std::size_t c = 0; c < f.class_orders.size(); ++c)
      if (f.class_orders[c] != 0 || f.class_time[c] != 0)
        out += fmt::format("folded-class {} {} {}\n", c, f.class_orders[c], f.class_time[c]);
    if (f.fetches != 0 || f.fetch_time != 0) out += fmt::format("folded-fetches {} {}\n", f.fetches, f.fetch_time);
    const Usage& u = m.usage;
    out += fmt::format("usage {} {} {} {} {}\n", u.one_bits, u.printer_chars, u.printer_lines, u.drum_words, u.drum_wait);
    for (std::uint32_t s = 0; s <= kSlots; ++s)
      if (f.slot_orders[s] != 0 || f.slot_time[s] != 0)
        out += fmt::format("folded-slot {} {} {}\n", s, f.slot_orders[s], f.slot_time[s]);
    for (std::uint32_t s = 1; s < kSlots; s += 2)
      if (m.cells_[s].slot.op == Machine::kBuffered)
        out += fmt::format("buffered {} {} {} {} {} {}\n", s, m.buffered_op_[s], m.cells_[s].slot.address, m.cells_[s].slot.cost,
                           m.cells_[s].slot.time_class, m.buffered_code_[s]);
    out += fmt::format("jumps {}", m.jump_count);
    for (auto j : m.jump_sources) out += fmt::format(" {}", j);
    out += "\n";
    return seal(std::move(out));
  }

  static Machine parse(const std::string& file_name, std::string contents) {
    const TextFile file(file_name, std::string(unseal(file_name, contents, kStateHeader)), "maniac-state", 3);
    const auto& lines = file.lines();
    if (lines.empty() || lines[0].fields[0].text != "profile" || lines[0].fields.size() != 2)
      throw InputError({file_name, lines.empty() ? 0 : lines[0].number, 1}, "state does not begin with its profile",
                       "profile NAME");
    const Profile profile = [&] {
      try {
        return find_profile(std::string(lines[0].fields[1].text));
      } catch (const InputError& e) {
        file.fail(lines[0], lines[0].fields[1], fmt::format("profile \"{}\" cannot be used", lines[0].fields[1].text),
                  "a profile name or a readable profile file");
      }
    }();
    Machine m(profile);
    for (auto& c : m.cells_) c.executions = 0;
    constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
    const auto num = [&](const TextLine& l, size_t i, std::int64_t lo, std::int64_t hi, const char* what) {
      return file.decimal(l, l.fields[i], lo, hi, what);
    };
    const auto slot_of = [&](const TextLine& l, size_t i) {
      const auto word = static_cast<std::uint32_t>(file.octal(l, l.fields[i], kMemoryWords, "word address"));
      const auto half = l.fields[i + 1].text;
      if (half != "L" && half != "R") file.fail(l, l.fields[i + 1], fmt::format("half \"{}\"", half), "L or R");
      return 2 * word + (half == "R" ? 1u : 0u);
    };
    std::optional<std::uint64_t> seed;  // absent from states written before it was kept: the default, 1
    struct Ledger { std::uint32_t slot; std::uint64_t executions; Nanoseconds extra; std::uint32_t cost; std::uint8_t cls; };
    std::vector<Ledger> ledger;
    for (size_t i = 1; i < lines.size(); ++i) {
      const TextLine& l = lines[i];
      const std::string_view key = l.fields[0].text;
      const auto need = [&](size_t n, const char* shape) { file.expect_fields(l, n, shape); };
      if (key == "registers") {
        need(3, "registers A R");
        m.a = file.word(l, l.fields[1]);
        m.r = file.word(l, l.fields[2]);
      } else if (key == "control") {
        need(3, "control WORD L|R");
        m.control = slot_of(l, 1);
      } else if (key == "overflow") {
        need(4, "overflow FLAG COUNT STOP");
        m.overflow = num(l, 1, 0, 1, "flag") == 1;
        m.overflows = static_cast<std::uint64_t>(num(l, 2, 0, kMax, "count"));
        m.stop_on_overflow = num(l, 3, 0, 1, "flag") == 1;
      } else if (key == "overflow-at") {  // absent from states written before they were kept: none
        need(3, "overflow-at SLOT COUNT");
        m.overflows_at[static_cast<std::size_t>(num(l, 1, 0, kSlots, "slot"))] = static_cast<std::uint64_t>(num(l, 2, 1, kMax, "count"));
      } else if (key == "clock") {
        need(2, "clock NANOSECONDS");
        m.clock = num(l, 1, 0, kMax, "clock");
      } else if (key == "orders") {
        need(2, "orders COUNT");
        m.orders = static_cast<std::uint64_t>(num(l, 1, 0, kMax, "order count"));
      } else if (key == "memory") {
        need(3, "memory ADDRESS WORD");
        m.memory[file.octal(l, l.fields[1], kMemoryWords, "address")] = file.word(l, l.fields[2]);
      } else if (key == "drum") {
        need(3, "drum ADDRESS WORD");
        m.drum.words[file.octal(l, l.fields[1], m.drum.words.size(), "drum address")] = file.word(l, l.fields[2]);
      } else if (key == "tape") {
        need(2, "tape WORD");
        m.tape.words.push_back(file.word(l, l.fields[1]));
      } else if (key == "tape-position") {
        need(2, "tape-position N");
        m.tape.position = static_cast<std::size_t>(num(l, 1, 0, static_cast<std::int64_t>(m.tape.words.size()), "tape position"));
      } else if (key == "print" || key == "print-tail") {
        if (l.fields.size() > 2) file.fail(l, l.fields[2], "printed text has a space", "spaces written as '_'");
        if (l.fields.size() == 2) m.printer.output += decode_text(l.fields[1].text);
        if (key == "print") m.printer.output += '\n';
      } else if (key == "read-around") {
        need(9, "read-around POLICY RATE RNG-HIGH RNG-LOW UNTIL ACCESSES FAILURES INJECTED");
        ReadAround& ra = m.read_around;
        const auto policy = parse_read_around_policy(l.fields[1].text);
        if (!policy) file.fail(l, l.fields[1], "unknown read-around policy", "off, count, warn, stop or inject");
        const std::string rate(l.fields[2].text);
        char* end = nullptr;
        const double r = std::strtod(rate.c_str(), &end);
        if (end != rate.c_str() + rate.size() || !(r >= 0 && r <= 1)) file.fail(l, l.fields[2], "bad error rate", "a rate from 0 to 1");
        ra = ReadAround(m.profile_, *policy, r);
        ra.rng_ = (file.octal(l, l.fields[3], std::uint64_t{1} << 32, "random state") << 32) |
                  file.octal(l, l.fields[4], std::uint64_t{1} << 32, "random state");
        ra.until_error_ = static_cast<std::uint64_t>(num(l, 5, 0, kMax, "count"));
        ra.accesses_ = static_cast<std::uint64_t>(num(l, 6, 0, kMax, "count"));
        ra.failures_ = static_cast<std::uint64_t>(num(l, 7, 0, kMax, "count"));
        ra.injected_ = static_cast<std::uint64_t>(num(l, 8, 0, kMax, "count"));
      } else if (key == "read-around-seed") {
        need(3, "read-around-seed SEED-HIGH SEED-LOW");
        seed = (file.octal(l, l.fields[1], std::uint64_t{1} << 32, "seed") << 32) | file.octal(l, l.fields[2], std::uint64_t{1} << 32, "seed");
      } else if (key == "spot") {
        need(6, "spot ADDRESS DISTURBED ROUND WORST FAILED");
        ReadAround& ra = m.read_around;
        const auto s = file.octal(l, l.fields[1], kMemoryWords, "spot");
        ra.disturbed_[s] = static_cast<std::uint32_t>(num(l, 2, 0, 0xffffffff, "count"));
        ra.round_[s] = num(l, 3, -1, kMax, "round");
        ra.worst_[s] = static_cast<std::uint32_t>(num(l, 4, 0, 0xffffffff, "count"));
        ra.failed_[s] = num(l, 5, 0, 1, "flag") == 1 ? 1 : 0;
      } else if (key == "ledger") {
        need(6, "ledger SLOT EXECUTIONS EXTRA COST CLASS");
        ledger.push_back({static_cast<std::uint32_t>(num(l, 1, 0, kSlots, "slot")),
                          static_cast<std::uint64_t>(num(l, 2, 0, kMax, "count")), num(l, 3, -kMax, kMax, "time"),
                          static_cast<std::uint32_t>(num(l, 4, 0, 0xffffffff, "cost")),
                          static_cast<std::uint8_t>(num(l, 5, 0, kTimeClassCount - 1, "time class"))});
      } else if (key == "folded-class") {
        need(4, "folded-class CLASS ORDERS TIME");
        const auto c = static_cast<std::size_t>(num(l, 1, 0, kTimeClassCount - 1, "time class"));
        m.folded_.class_orders[c] = static_cast<std::uint64_t>(num(l, 2, 0, kMax, "count"));
        m.folded_.class_time[c] = num(l, 3, 0, kMax, "time");
      } else if (key == "folded-fetches") {
        need(3, "folded-fetches FETCHES TIME");
        m.folded_.fetches = static_cast<std::uint64_t>(num(l, 1, 0, kMax, "count"));
        m.folded_.fetch_time = num(l, 2, 0, kMax, "time");
      } else if (key == "usage") {  // absent from states written before it was kept: zeros
        need(6, "usage ONE-BITS CHARACTERS LINES DRUM-WORDS DRUM-WAIT");
        Usage& u = m.usage;
        u.one_bits = static_cast<std::uint64_t>(num(l, 1, 0, kMax, "count"));
        u.printer_chars = static_cast<std::uint64_t>(num(l, 2, 0, kMax, "count"));
        u.printer_lines = static_cast<std::uint64_t>(num(l, 3, 0, kMax, "count"));
        u.drum_words = static_cast<std::uint64_t>(num(l, 4, 0, kMax, "count"));
        u.drum_wait = num(l, 5, 0, kMax, "time");
      } else if (key == "folded-slot") {
        need(4, "folded-slot SLOT ORDERS TIME");
        const auto s = static_cast<std::size_t>(num(l, 1, 0, kSlots, "slot"));
        m.folded_.slot_orders[s] = static_cast<std::uint64_t>(num(l, 2, 0, kMax, "count"));
        m.folded_.slot_time[s] = num(l, 3, 0, kMax, "time");
      } else if (key == "buffered" || key == "jumps") {
        continue;  // applied once memory is decoded, below
      } else {
        file.fail(l, l.fields[0], fmt::format("unknown entry \"{}\"", key), "a saved-state entry (docs/machine.md)");
      }
    }
    if (seed) m.read_around.seed_ = *seed;  // after the read-around entry, which makes the model anew
    for (std::uint32_t s = 0; s <= kSlots; ++s) m.cells_[s].slot = m.decode(s);
    m.decoded_.fill(1);
    // Executions counted under a decode the memory no longer holds are folded,
    // just as the uninterrupted run folds them when it decodes the slot again.
    for (const Ledger& e : ledger) {
      const auto& slot = m.cells_[e.slot].slot;
      if (slot.cost == e.cost && slot.time_class == e.cls) {
        m.cells_[e.slot].executions = e.executions;
        m.extra_time_[e.slot] = e.extra;
      } else {
        const Machine::Slot counted{e.cost, 0, 0, e.cls};
        Machine::add_share(m.folded_, Machine::share_of(e.slot, counted, e.executions, e.extra, m.profile_.fetch));
      }
    }
    for (const TextLine& l : lines) {
      if (l.fields[0].text == "buffered") {
        file.expect_fields(l, 7, "buffered SLOT OP ADDRESS COST CLASS CODE");
        const auto s = static_cast<std::uint32_t>(num(l, 1, 0, kSlots - 1, "slot"));
        if (s % 2 == 0) file.fail(l, l.fields[1], fmt::format("slot {} is a left order", s), "an odd slot: only a right order is buffered");
        const auto op = static_cast<std::uint8_t>(num(l, 2, 0, 255, "operation"));
        const auto address = static_cast<std::uint16_t>(num(l, 3, 0, kAddressMask, "address"));
        // A sealed file is no proof that a run wrote it: the buffered order
        // must be one the decoder could have made, or the order loop would
        // run what no order is (254 would buffer itself for ever).
        if (!decodable(op, address))
          file.fail(l, l.fields[2], fmt::format("operation {} with address {} is no decoded order", op, address),
                    fmt::format("an order code 0-{} whose address fits it, {} (address beyond memory) or {} (illegal order)",
                                kOpCount - 1, Machine::kBadAddress, Machine::kIllegal));
        m.buffered_op_[s] = op;
        m.cells_[s].slot = {static_cast<std::uint32_t>(num(l, 4, 0, 0xffffffff, "cost")), address, Machine::kBuffered,
                       static_cast<std::uint8_t>(num(l, 5, 0, kTimeClassCount - 1, "time class")), 0,
                       static_cast<std::uint16_t>(s)};
        m.buffered_code_[s] = static_cast<std::uint8_t>(num(l, 6, 0, (1u << kOpBits) - 1, "operation code"));
      } else if (l.fields[0].text == "jumps") {
        file.expect_fields(l, 2 + m.jump_sources.size(), "jumps COUNT and 64 slots");
        m.jump_count = static_cast<std::uint32_t>(num(l, 1, 0, 0xffffffff, "count"));
        for (size_t j = 0; j < m.jump_sources.size(); ++j)
          m.jump_sources[j] = static_cast<std::uint32_t>(num(l, 2 + j, 0, kSlots, "slot"));
      }
    }
    return m;
  }
};

std::string format_state(const Machine& machine) { return StateCodec::format(machine); }
Machine parse_state(const std::string& file_name, std::string contents) {
  return StateCodec::parse(file_name, std::move(contents));
}
void save_state(const std::string& path, const Machine& machine) { write_file_atomically(path, format_state(machine)); }
Machine load_state(const std::string& path) { return parse_state(path, read_file(path, kStateFile)); }

}  // namespace maniac
