#include "sim/programs/program.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "asm/assembler.hpp"
#include "emulator/files/atomic_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/read_around.hpp"


namespace maniac::sim {

std::uint32_t AssembledProgram::slot(const std::string& name) const {
  const auto it = slots.find(name);
  if (it == slots.end()) throw std::runtime_error(fmt::format("{} has no symbol {}", file, name));
  return it->second;
}

std::uint32_t AssembledProgram::address(const std::string& name) const { return slot(name) / 2; }

std::string program_source_path(const std::string& file) { return home_path("asm/programs/" + file); }

AssembledProgram assemble_program(const std::string& file) {
  AssembledProgram out;
  out.file = program_source_path(file);
  const assembly::Assembly a = assembly::assemble(out.file, read_file(out.file));
  if (!a.ok()) throw std::runtime_error(fmt::format("asm/programs/{} does not assemble:\n{}", file, assembly::format_diagnostics(a)));
  out.image = a.image();
  for (const assembly::SymbolInfo& s : a.program.symbols) {
    const bool label = s.kind == assembly::SymbolInfo::Kind::Label && s.placed && s.section == assembly::Section::Memory;
    const bool equ = s.kind == assembly::SymbolInfo::Kind::Equ && s.state == assembly::SymbolInfo::State::Done;
    if (!label && !equ) continue;
    const auto word = static_cast<std::uint32_t>(s.value.number);
    out.slots[s.name] = 2 * word + (s.value.half == assembly::Half::Right ? 1u : 0u);
  }
  out.code_words = out.image.present.count();
  return out;
}

double ProgramRun::minutes_per_cycle() const {
  return timed_cycles > 0 ? static_cast<double>(timed.total()) / 60e9 / timed_cycles : 0.0;
}

std::vector<std::string> profile_list(const std::string& spec) {
  if (spec != "all") {
    (void)find_profile(spec);
    return {spec};
  }
  std::vector<std::string> out = available_profiles();
  const auto first = std::find(out.begin(), out.end(), "maniac");
  if (first != out.end()) std::rotate(out.begin(), first, first + 1);
  return out;
}

Profile program_profile(const std::string& name, std::size_t drum_words, std::string* note) {
  Profile p = find_profile(name);
  if (p.drum_words < drum_words) {
    const std::uint32_t track = std::max<std::uint32_t>(p.drum_words_per_track, 1);
    const auto enlarged = static_cast<std::uint32_t>((drum_words + track - 1) / track * track);
    if (note)
      *note = fmt::format("profile {}: drum enlarged from {} to {} words (the program needs {}); drum timing unchanged", p.name,
                          p.drum_words, enlarged, drum_words);
    p.drum_words = enlarged;
  }
  return p;
}

std::unique_ptr<Machine> program_machine(const AssembledProgram& program, const Profile& profile, Tape tape) {
  auto m = std::make_unique<Machine>(profile);
  m->load(program.image);
  m->tape = std::move(tape);
  m->stop_on_overflow = true;
  m->read_around = ReadAround(m->profile(), ReadAroundPolicy::Stop);
  return m;
}

void CycleClock::close(const Machine& m, std::size_t drum_words, CycleComparison& c) {
  c.machine_time = m.clock - clock_;
  c.orders = m.orders - orders_;
  restart(m);
  if (!checksums_) return;
  const std::uint64_t memory = state_checksum(m.memory.data(), m.memory.size(), kChecksumStart);
  c.state_checksum = state_checksum(m.drum.words.data(), std::min(drum_words, m.drum.words.size()), memory);
}

void append_loader_block(std::vector<Word>& tape, std::uint32_t address, const std::vector<Word>& words, Word drum_control) {
  tape.push_back(static_cast<Word>(words.size()) * (Word{1} << 20) + address);
  tape.push_back(drum_control);
  tape.insert(tape.end(), words.begin(), words.end());
}

void check_word(CycleComparison& c, std::vector<std::string>& differing, Word machine, Word model,
                const std::function<std::string()>& what) {
  ++c.state_words;
  if (machine == model) return;
  ++c.differing_words;
  if (differing.size() < 20)
    differing.push_back(fmt::format("cycle {} {}: machine {:014o}, model {:014o}", c.cycle, what(), bits(machine), bits(model)));
}

}  // namespace maniac::sim
