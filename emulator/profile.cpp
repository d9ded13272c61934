#include "emulator/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <toml++/toml.h>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/toml_file.hpp"

namespace maniac {

std::string_view provenance_name(Provenance p) {
  switch (p) {
    case Provenance::Sourced: return "sourced";
    case Provenance::Secondary: return "secondary";
    case Provenance::Derived: return "derived";
    case Provenance::Assumed: return "assumed";
  }
  return "?";
}

namespace {

enum class Kind { Microseconds, Count, AddressList, Choice };

// A [semantics] entry: its words, and what each sets.
struct Choice {
  const char* word;
  void (*set)(Semantics&);
};
struct ChoiceList {
  const char* key;
  std::vector<Choice> choices;
  const char* refusal = nullptr;  // a word the model knows but does not run, and why
};
const ChoiceList kChoices[] = {
    {"multiply",
     {{"round", [](Semantics& s) { s.multiply = arith::Rounding::Round; }},
      {"truncate", [](Semantics& s) { s.multiply = arith::Rounding::Truncate; }}}},
    {"address_store",
     {{"right-end", [](Semantics& s) { s.address_store = AddressSource::RightEnd; }},
      {"planning-and-coding", [](Semantics& s) { s.address_store = AddressSource::PlanningAndCoding; }}}},
    {"shifts",
     {{"20-left", [](Semantics& s) { s.shifts = ShiftCodes::LeftIs20; }},
      {"20-right", [](Semantics& s) { s.shifts = ShiftCodes::RightIs20; }}}},
    {"order_layout",
     {{"operation-first", [](Semantics& s) { s.order_layout = OrderLayout::OperationFirst; }}},
     "address-first"},
};
const ChoiceList* choices_of(const char* key) {
  for (const auto& c : kChoices)
    if (std::string_view(c.key) == key) return &c;
  return nullptr;
}

struct Entry {
  const char* section;
  const char* key;
  Kind kind;
  Nanoseconds Profile::*time = nullptr;
  std::uint32_t Profile::*count = nullptr;
  std::vector<std::uint32_t> Profile::*list = nullptr;
};

// Every key a profile must give. Adding a constant to the model means adding it here.
const Entry kEntries[] = {
    {"time", "fetch", Kind::Microseconds, &Profile::fetch},
    {"time", "add_type", Kind::Microseconds, &Profile::add_type},
    {"time", "multiply", Kind::Microseconds, &Profile::multiply},
    {"time", "multiply_per_one_bit", Kind::Microseconds, &Profile::multiply_per_one_bit},
    {"time", "divide", Kind::Microseconds, &Profile::divide},
    {"time", "transfer", Kind::Microseconds, &Profile::transfer},
    {"time", "store", Kind::Microseconds, &Profile::store},
    {"time", "address_store", Kind::Microseconds, &Profile::address_store},
    {"time", "shift", Kind::Microseconds, &Profile::shift},
    {"time", "shift_per_place", Kind::Microseconds, &Profile::shift_per_place},
    {"time", "halt", Kind::Microseconds, &Profile::halt},
    {"time", "drum_order", Kind::Microseconds, &Profile::drum_order},
    {"time", "tape_word", Kind::Microseconds, &Profile::tape_word},
    {"time", "printer_char", Kind::Microseconds, &Profile::printer_char},
    {"time", "printer_line", Kind::Microseconds, &Profile::printer_line},
    {"memory", "words", Kind::Count, nullptr, &Profile::memory_words},
    {"memory", "read_around_limit", Kind::Count, nullptr, &Profile::read_around_limit},
    {"memory", "regeneration_spot", Kind::Microseconds, &Profile::regeneration_spot},
    {"memory", "weak_spots", Kind::AddressList, nullptr, nullptr, &Profile::weak_spots},
    {"memory", "weak_spot_limit", Kind::Count, nullptr, &Profile::weak_spot_limit},
    {"drum", "words", Kind::Count, nullptr, &Profile::drum_words},
    {"drum", "words_per_track", Kind::Count, nullptr, &Profile::drum_words_per_track},
    {"drum", "revolution", Kind::Microseconds, &Profile::drum_revolution},
    {"semantics", "multiply", Kind::Choice},
    {"semantics", "address_store", Kind::Choice},
    {"semantics", "shifts", Kind::Choice},
    {"semantics", "order_layout", Kind::Choice},
};

Location where(const std::string& file, const toml::source_region& r) { return location_of(file, r); }

Provenance parse_provenance(const std::string& file, const toml::node& node) {
  const auto* s = node.as_string();
  if (s != nullptr) {
    const std::string& v = s->get();
    if (v == "sourced") return Provenance::Sourced;
    if (v == "secondary") return Provenance::Secondary;
    if (v == "derived") return Provenance::Derived;
    if (v == "assumed") return Provenance::Assumed;
  }
  throw InputError(where(file, node.source()), "bad provenance", "\"sourced\", \"secondary\", \"derived\" or \"assumed\"");
}

}  // namespace

Profile load_profile(const std::string& path) {
  std::string text;
  try {
    text = read_file(path, kProfileFile);
  } catch (const UnreadableFile& e) {
    throw InputError({path, 0, 0}, e.reason(), "a readable profile file");
  }
  return parse_profile(path, text);
}

Profile parse_profile(const std::string& path, const std::string& text) {
  const toml::table root = parse_toml(path, text);
  Profile p;
  p.file = path;
  auto string_key = [&](const char* key, std::string& out) {
    const auto* n = root.get(key);
    if (n == nullptr) throw InputError({path, 1, 1}, fmt::format("missing key '{}'", key), "a string");
    if (!n->is_string()) throw InputError(where(path, n->source()), fmt::format("'{}' is not a string", key), "a string");
    out = n->as_string()->get();
  };
  string_key("name", p.name);
  string_key("title", p.title);

  // Reject anything the model does not know: a misspelt key must not pass silently.
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "name" || k == "title") continue;
    const auto* section = node.as_table();
    const bool known_section = std::any_of(std::begin(kEntries), std::end(kEntries),
                                           [&](const Entry& e) { return k == e.section; });
    if (section == nullptr || !known_section)
      throw InputError(where(path, node.source()), fmt::format("unknown key '{}'", k), "name, title, [time], [memory], [drum] or [semantics]");
    for (const auto& [sub_key, value] : *section) {
      const std::string sub(sub_key.str());
      const bool known = std::any_of(std::begin(kEntries), std::end(kEntries),
                                     [&](const Entry& e) { return k == e.section && sub == e.key; });
      if (!known) throw InputError(where(path, value.source()), fmt::format("unknown key '{}.{}'", k, sub), "a constant of the machine model");
    }
  }

  for (const Entry& e : kEntries) {
    const std::string full = fmt::format("{}.{}", e.section, e.key);
    const auto* node = root.at_path(full).node();
    if (node == nullptr) throw InputError({path, 0, 0}, fmt::format("missing key '{}'", full), "every constant of the model");
    const auto* t = node->as_table();
    if (t == nullptr)
      throw InputError(where(path, node->source()), fmt::format("'{}' is not a table", full),
                       "{ value = ..., provenance = \"...\", source = \"...\" }");
    for (const auto& [k, v] : *t)
      if (k.str() != "value" && k.str() != "provenance" && k.str() != "source")
        throw InputError(where(path, v.source()), fmt::format("unknown key '{}' in '{}'", k.str(), full), "value, provenance, source");
    Constant c;
    c.key = full;
    const auto* prov = t->get("provenance");
    const auto* src = t->get("source");
    const auto* val = t->get("value");
    if (prov == nullptr || src == nullptr || val == nullptr)
      throw InputError(where(path, node->source()), fmt::format("'{}' lacks value, provenance or source", full), "all three");
    c.provenance = parse_provenance(path, *prov);
    if (!src->is_string() || src->as_string()->get().empty())
      throw InputError(where(path, src->source()), fmt::format("'{}.source' is not a non-empty string", full), "where the value is said, or why it is assumed");
    c.source = src->as_string()->get();

    if (e.kind == Kind::Choice) {
      const ChoiceList& list = *choices_of(e.key);
      const auto* word = val->as_string();
      std::string expected;
      for (const auto& c : list.choices) expected += (expected.empty() ? "\"" : " or \"") + std::string(c.word) + "\"";
      if (word == nullptr) throw InputError(where(path, val->source()), fmt::format("'{}.value' is not a string", full), expected);
      if (list.refusal != nullptr && word->get() == list.refusal)
        throw InputError(where(path, val->source()),
                         fmt::format("'{}' = \"{}\" is Planning and Coding's layout, which this model does not run "
                                     "(the assembler and every program place the operation first)", full, word->get()),
                         expected);
      const auto it = std::find_if(list.choices.begin(), list.choices.end(),
                                   [&](const Choice& c) { return word->get() == c.word; });
      if (it == list.choices.end())
        throw InputError(where(path, val->source()), fmt::format("'{}' = \"{}\" is not a choice of the model", full, word->get()), expected);
      it->set(p.semantics);
      c.choice = word->get();
    } else if (e.kind == Kind::AddressList) {
      const auto* arr = val->as_array();
      if (arr == nullptr) throw InputError(where(path, val->source()), fmt::format("'{}.value' is not an array", full), "an array of addresses");
      for (const auto& item : *arr) {
        const auto* i = item.as_integer();
        if (i == nullptr || i->get() < 0 || i->get() >= kMemoryWords)
          throw InputError(where(path, item.source()), fmt::format("bad address in '{}'", full), "an integer from 0 to 1023");
        (p.*(e.list)).push_back(static_cast<std::uint32_t>(i->get()));
      }
      c.value = static_cast<double>(arr->size());
    } else {
      double v;
      if (const auto* i = val->as_integer()) v = static_cast<double>(i->get());
      else if (const auto* f = val->as_floating_point()) v = f->get();
      else throw InputError(where(path, val->source()), fmt::format("'{}.value' is not a number", full), "a number");
      c.value = v;
      if (e.kind == Kind::Microseconds) {
        const double ns = v * 1000.0;
        if (!(v >= 0) || v > 1e9 || std::fabs(ns - std::round(ns)) > 1e-6)
          throw InputError(where(path, val->source()), fmt::format("'{}' = {} is not a time the clock can hold", full, v),
                           "microseconds from 0 to 1e9 with at most 3 decimals");
        p.*(e.time) = static_cast<Nanoseconds>(std::llround(ns));
      } else {
        if (!(v >= 0) || v > 4e9 || v != std::floor(v))
          throw InputError(where(path, val->source()), fmt::format("'{}' = {} is not a count", full, v), "a whole number from 0 to 4e9");
        p.*(e.count) = static_cast<std::uint32_t>(v);
      }
    }
    p.constants.push_back(std::move(c));
  }

  // Located at the value the complaint is about.
  const auto bad = [&](const char* key, const std::string& what, const std::string& expected) {
    const toml::node* n = root.at_path(fmt::format("{}.value", key)).node();
    throw InputError(n ? where(path, n->source()) : Location{path, 0, 0}, what, expected);
  };
  if (p.memory_words != kMemoryWords)
    bad("memory.words", fmt::format("memory.words is {}", p.memory_words), "1024: MANIAC I's Williams memory");
  if (p.drum_words == 0 || p.drum_words_per_track == 0 || p.drum_words % p.drum_words_per_track != 0)
    bad("drum.words", "drum.words is not a whole number of tracks", "words a multiple of words_per_track, both above 0");
  // The control word names a drum word in 20 bits (docs/machine.md, "Drum"):
  // a larger drum could not be addressed, and would only take memory.
  if (p.drum_words > (std::uint64_t{1} << 20))
    bad("drum.words", fmt::format("drum.words is {}", p.drum_words), "at most 1048576 (2^20: the drum address is 20 bits)");
  if (p.drum_revolution < p.drum_words_per_track)
    bad("drum.revolution", "drum.revolution is shorter than one nanosecond per word", "a longer revolution");
  // The clock is in whole nanoseconds, so a drum word takes a whole number of
  // them; the revolution is then exactly words_per_track of those.
  p.drum_word = p.drum_revolution / p.drum_words_per_track;
  p.drum_revolution = p.drum_word * p.drum_words_per_track;
  if (p.read_around_limit == 0) bad("memory.read_around_limit", "memory.read_around_limit is 0", "a limit of at least 1");
  if (p.regeneration_spot == 0) bad("memory.regeneration_spot", "memory.regeneration_spot is 0", "a time above 0");
  return p;
}

std::string profile_directory() { return home_path("emulator/profiles"); }

std::vector<std::string> available_profiles() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(profile_directory(), ec))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Profile find_profile(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".toml")) return load_profile(name_or_path);
  const std::string path = profile_directory() + "/" + name_or_path + ".toml";
  if (!std::filesystem::exists(path)) {
    std::string known;
    for (const auto& n : available_profiles()) known += (known.empty() ? "" : ", ") + n;
    throw InputError({name_or_path, 0, 0}, "no such profile", "one of: " + known);
  }
  return load_profile(path);
}

std::string describe_profile(const Profile& p) {
  std::string out = fmt::format("profile {}: {}\n  from {}\n", p.name, p.title, p.file);
  for (const auto& c : p.constants)
    out += fmt::format("  {:<28} {:>12} {:<10} {}\n", c.key, c.choice.empty() ? fmt::format("{:g}", c.value) : c.choice,
                       provenance_name(c.provenance), c.source);
  out += fmt::format("  {:<28} {:>12} {:<10} {}\n", "drum.word (us)", fmt::format("{:g}", p.drum_word / 1000.0), "derived",
                     "drum.revolution / drum.words_per_track, in whole nanoseconds");
  return out;
}

}  // namespace maniac
