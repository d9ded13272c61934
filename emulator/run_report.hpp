// What a run prints when it stops: why, where, how many orders, how much
// machine time, and where the time went (by order class and by program
// section). Sections are the image's symbols named "sec_NAME" (labels in the
// source): each runs from its address to the next one's.
#pragma once

#include <string>
#include <vector>

#include "emulator/image.hpp"
#include "emulator/machine.hpp"

namespace maniac {

std::string describe_stop(const Machine& m, const Stop& stop);
// The orders that overflowed, most overflows first (at most `most`), with their counts.
std::string describe_overflows(const Machine& m, std::size_t most);

struct Section {
  std::string name;
  std::uint32_t first_word;  // to the next section's first word
};
std::vector<Section> sections_of(const std::vector<Symbol>& symbols);

struct SectionTime {
  std::string name;
  std::uint64_t orders;
  Nanoseconds time;
};
std::vector<SectionTime> time_by_section(const Breakdown& b, const std::vector<Section>& sections);

std::string describe_breakdown(const Machine& m, const std::vector<Section>& sections);

}  // namespace maniac
